// DDS Security of a participant (docs/design.md, "Security"): Fast DDS's built-in
// PKI-DH authentication, Access-Permissions access control and AES-GCM-GMAC
// encryption, with the material that launch_scripts/make_security.sh makes.
#pragma once

#include <fastdds/rtps/attributes/PropertyPolicy.h>

#include <filesystem>
#include <optional>
#include <string>

namespace ifom::dds {

// The identity a participant authenticates with: its kind's certificate and key in the
// folder of make_security.sh, with that folder's CA, governance and permissions.
struct SecurityIdentity {
  std::filesystem::path dir; // ca.pem, governance.p7s, permissions.p7s, <kind>.pem/.key
  std::string kind;          // ats, oc, plant, vobc, operator, monitor, launcher
};

// The environment variable that names the folder; unset or empty: no security.
inline constexpr const char *kSecurityDirVariable = "IFOM_SECURITY_DIR";

// The kind of a participant by the first '.'-separated part of its name: "ats", "oc",
// "plant", "vobc", "operator", "monitor" and "launcher" are their own kind;
// "recorder" (ifom_record) and "stats" (ifom_stats) are monitors. Empty for any
// other name (a participant the material has no identity for).
std::string security_kind(const std::string &participant_name);

// With IFOM_SECURITY_DIR set: the identity of security_kind(participant_name) in it
// (throws DdsError for a name of no kind); without: none.
std::optional<SecurityIdentity> security_from_environment(const std::string &participant_name);

// The participant properties that turn the three plugins on for `identity` (paths as
// file:///absolute). Throws DdsError naming a missing file: Fast DDS itself only says
// that it cannot create the participant.
eprosima::fastrtps::rtps::PropertyPolicy security_properties(const SecurityIdentity &identity);

} // namespace ifom::dds

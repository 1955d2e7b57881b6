#include "ifom/dds/security.hpp"

#include "ifom/dds/participant.hpp"

#include <array>
#include <cstdlib>
#include <utility>

namespace ifom::dds {

std::string security_kind(const std::string &participant_name) {
  const std::string first = participant_name.substr(0, participant_name.find('.'));
  static const std::array<std::pair<const char *, const char *>, 9> kinds{{
      {"ats", "ats"},
      {"oc", "oc"},
      {"plant", "plant"},
      {"vobc", "vobc"},
      {"operator", "operator"},
      {"monitor", "monitor"},
      {"launcher", "launcher"},
      {"recorder", "monitor"},
      {"stats", "monitor"},
  }};
  for (const auto &[name, kind] : kinds) {
    if (first == name) {
      return kind;
    }
  }
  return {};
}

std::optional<SecurityIdentity> security_from_environment(const std::string &participant_name) {
  const char *dir = std::getenv(kSecurityDirVariable);
  if (dir == nullptr || *dir == '\0') {
    return std::nullopt;
  }
  std::string kind = security_kind(participant_name);
  if (kind.empty()) {
    throw DdsError(std::string(kSecurityDirVariable) + " is set but participant '" +
                   participant_name + "' is of no security kind (docs/design.md, \"Security\")");
  }
  return SecurityIdentity{dir, std::move(kind)};
}

eprosima::fastrtps::rtps::PropertyPolicy security_properties(const SecurityIdentity &identity) {
  const std::filesystem::path dir = std::filesystem::absolute(identity.dir);
  const auto uri = [&](const std::string &file) {
    const std::filesystem::path path = dir / file;
    if (!std::filesystem::is_regular_file(path)) {
      throw DdsError("security material missing: " + path.string() +
                     " (launch_scripts/make_security.sh " + dir.string() + ")");
    }
    return "file://" + path.string();
  };
  eprosima::fastrtps::rtps::PropertyPolicy policy;
  auto &properties = policy.properties();
  const auto set = [&](const char *name, const std::string &value) {
    properties.emplace_back(name, value);
  };
  set("dds.sec.auth.plugin", "builtin.PKI-DH");
  set("dds.sec.auth.builtin.PKI-DH.identity_ca", uri("ca.pem"));
  set("dds.sec.auth.builtin.PKI-DH.identity_certificate", uri(identity.kind + ".pem"));
  set("dds.sec.auth.builtin.PKI-DH.private_key", uri(identity.kind + ".key"));
  set("dds.sec.access.plugin", "builtin.Access-Permissions");
  set("dds.sec.access.builtin.Access-Permissions.permissions_ca", uri("ca.pem"));
  set("dds.sec.access.builtin.Access-Permissions.governance", uri("governance.p7s"));
  set("dds.sec.access.builtin.Access-Permissions.permissions", uri("permissions.p7s"));
  set("dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC");
  return policy;
}

} // namespace ifom::dds

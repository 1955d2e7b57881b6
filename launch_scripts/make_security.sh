#!/usr/bin/env bash
# Makes the DDS Security material of the fleet (Fast DDS's built-in plugins PKI-DH,
# Access-Permissions and AES-GCM-GMAC; docs/design.md, "Security"): one CA, one
# certificate and key per participant kind, the governance and the permissions, both
# signed by the CA. The participants find it through IFOM_SECURITY_DIR
# (common/dds participant.hpp; run_scenario.sh --secure sets it).
#
# usage: launch_scripts/make_security.sh [DIR] [--days N]
#   DIR        where to write it (default: build/security); made if missing
#   --days N   validity of the certificates and of the permissions from now (default 365)
#   --help
#
# Idempotent: a CA, key or certificate already in DIR is kept (so that participants
# started with the old material still authenticate); the governance and the
# permissions are rewritten and signed again. Keys stay in DIR (mode 0700): never
# commit them.
#
# Kinds (the first part of a participant's name; participant.cpp, security_kind):
#   ats       writes operation commands, capacity and route requests (alone)
#   oc        writes switch states, section states, route status, movement
#             authorities and radar neighbour sets (alone)
#   plant     writes the vehicles' states, sensor data and multibody states
#   vobc      writes traction/brake commands and V2V messages
#   operator  writes passenger flow forecasts (alone)
#   monitor   reads every topic, writes nothing but its own status and events
#             (ifom_monitor, ifom_record, ifom_stats)
#   launcher  writes process fault notices (ifom_fault)
# Every kind reads every ifom/ topic and writes ifom/sim/status and ifom/events (each
# participant reports itself) and Fast DDS's statistics topics (--statistics).
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
repo=$(cd "$here/.." && pwd)

usage() { sed -n '2,28p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'; }

dir="" days=365
while [ $# -gt 0 ]; do
  case "$1" in
    --days) days=${2:?--days needs a value}; shift 2 ;;
    -h|--help) usage; exit 0 ;;
    -*) echo "make_security: unknown option $1" >&2; usage >&2; exit 64 ;;
    *) [ -z "$dir" ] || { echo "make_security: one folder only" >&2; exit 64; }
       dir=$1; shift ;;
  esac
done
[[ $days =~ ^[1-9][0-9]*$ ]] || { echo "make_security: --days is a whole number > 0, not $days" >&2; exit 64; }
[ -n "$dir" ] || dir="$repo/build/security"
command -v openssl >/dev/null || { echo "make_security: openssl not found (launch_scripts/install_deps.sh)" >&2; exit 4; }
mkdir -p "$dir"
chmod 0700 "$dir"
dir=$(cd "$dir" && pwd)

kinds=(ats oc plant vobc operator monitor launcher)
org="IFOM" country="DE"
# The domains the material is for: every valid DDS domain id (0..232).
domains="<domains><id_range><min>0</min><max>232</max></id_range></domains>"

# 1. The CA (identity and permissions CA in one). Fast DDS 2.9 wants digitalSignature
#    in its key usage, beside keyCertSign.
if [ ! -f "$dir/ca.key" ] || [ ! -f "$dir/ca.pem" ]; then
  openssl ecparam -name prime256v1 -genkey -noout -out "$dir/ca.key"
  openssl req -x509 -new -sha256 -key "$dir/ca.key" -days "$days" -out "$dir/ca.pem" \
    -subj "/C=$country/O=$org/CN=IFOM CA" \
    -addext "basicConstraints=critical,CA:TRUE" \
    -addext "keyUsage=critical,keyCertSign,cRLSign,digitalSignature"
fi

# 2. One key and certificate per kind, subject /C=DE/O=IFOM/CN=<kind>.
for kind in "${kinds[@]}"; do
  [ -f "$dir/$kind.key" ] && [ -f "$dir/$kind.pem" ] && continue
  openssl ecparam -name prime256v1 -genkey -noout -out "$dir/$kind.key"
  openssl req -new -sha256 -key "$dir/$kind.key" -subj "/C=$country/O=$org/CN=$kind" \
    -out "$dir/$kind.csr"
  printf 'basicConstraints=CA:FALSE\nkeyUsage=critical,digitalSignature,keyAgreement\n' \
    >"$dir/$kind.ext"
  openssl x509 -req -sha256 -in "$dir/$kind.csr" -CA "$dir/ca.pem" -CAkey "$dir/ca.key" \
    -CAcreateserial -days "$days" -extfile "$dir/$kind.ext" -out "$dir/$kind.pem" 2>/dev/null
  rm -f "$dir/$kind.csr" "$dir/$kind.ext"
done
chmod 0600 "$dir"/*.key

# 3. Governance: only authenticated participants join; every RTPS message after the
#    handshake (discovery of endpoints, heartbeats, data) is encrypted whole (AES-GCM,
#    rtps_protection), and every topic is under read and write access control. Not
#    per endpoint (metadata/data protection): that needs a key exchange per matched
#    reader and writer, and with it a VOBC of three_vehicle_ifom never got its
#    operation command (Fast DDS 2.9.1).
cat >"$dir/governance.xml" <<EOF
<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_governance.xsd">
  <domain_access_rules>
    <domain_rule>
      $domains
      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>
      <enable_join_access_control>true</enable_join_access_control>
      <discovery_protection_kind>NONE</discovery_protection_kind>
      <liveliness_protection_kind>NONE</liveliness_protection_kind>
      <rtps_protection_kind>ENCRYPT</rtps_protection_kind>
      <topic_access_rules>
        <topic_rule>
          <topic_expression>*</topic_expression>
          <enable_discovery_protection>false</enable_discovery_protection>
          <enable_liveliness_protection>false</enable_liveliness_protection>
          <enable_read_access_control>true</enable_read_access_control>
          <enable_write_access_control>true</enable_write_access_control>
          <metadata_protection_kind>NONE</metadata_protection_kind>
          <data_protection_kind>NONE</data_protection_kind>
        </topic_rule>
      </topic_access_rules>
    </domain_rule>
  </domain_access_rules>
</dds>
EOF

# 4. Permissions: one grant per kind, default DENY. The subject is written in the
#    reverse order of the certificate's (CN first). Partition "*": the per-vehicle
#    partitions (docs/design.md, "Partitions, not content filters") and the default one.
topics() { # topic names...
  local t
  printf '<topics>'
  for t in "$@"; do printf '<topic>%s</topic>' "$t"; done
  printf '</topics><partitions><partition>*</partition></partitions>'
}
writes_of() { # kind: the topics only it (or its kind) may write
  case $1 in
    ats) echo "ifom/ats/operation_command ifom/ats/capacity ifom/ats/route_request" ;;
    oc) echo "ifom/oc/switch_state ifom/oc/section_state ifom/oc/route_status ifom/oc/movement_authority ifom/oc/radar_neighbours" ;;
    plant) echo "ifom/vehicle/state ifom/vehicle/cycle_state ifom/vehicle/sensors ifom/vehicle/multibody" ;;
    vobc) echo "ifom/vehicle/command ifom/vehicle/v2v" ;;
    operator) echo "ifom/ats/forecast" ;;
    monitor) echo "" ;;
    launcher) echo "ifom/sim/process_fault" ;;
  esac
}
# a day back: clocks of other hosts may be behind this one
not_before=$(date -u -d "-1 day" +%Y-%m-%dT%H:%M:%S)
not_after=$(date -u -d "+$days days" +%Y-%m-%dT%H:%M:%S)
{
  echo '<?xml version="1.0" encoding="UTF-8"?>'
  echo '<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"'
  echo '     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_permissions.xsd">'
  echo '  <permissions>'
  for kind in "${kinds[@]}"; do
    read -ra own <<<"$(writes_of "$kind")"
    echo "    <grant name=\"$kind\">"
    echo "      <subject_name>CN=$kind, O=$org, C=$country</subject_name>"
    echo "      <validity><not_before>$not_before</not_before><not_after>$not_after</not_after></validity>"
    echo "      <allow_rule>"
    echo "        $domains"
    echo "        <publish>$(topics "${own[@]}" ifom/sim/status ifom/events '_fastdds_statistics_*')</publish>"
    echo "        <subscribe>$(topics 'ifom/*' '_fastdds_statistics_*')</subscribe>"
    echo "      </allow_rule>"
    echo "      <default>DENY</default>"
    echo "    </grant>"
  done
  echo '  </permissions>'
  echo '</dds>'
} >"$dir/permissions.xml"

for doc in governance permissions; do
  openssl smime -sign -text -in "$dir/$doc.xml" -out "$dir/$doc.p7s.tmp" \
    -signer "$dir/ca.pem" -inkey "$dir/ca.key"
  mv "$dir/$doc.p7s.tmp" "$dir/$doc.p7s"
done
echo "make_security: material for ${kinds[*]} in $dir (valid until $(openssl x509 -enddate -noout -in "$dir/ca.pem" | cut -d= -f2))"

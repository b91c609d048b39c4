#!/usr/bin/env bash
# Creates or extends a DDS Security keystore in the SROS2 layout (docs/security.md):
#
#   launch_scripts/make_keystore.sh KEYSTORE NAME [NAME ...]
#
#   KEYSTORE/public/{identity_ca,permissions_ca}.cert.pem   the two CA certificates
#   KEYSTORE/private/{identity_ca,permissions_ca}.key.pem   their keys (keep private/ away
#                                                           from the robots)
#   KEYSTORE/enclaves/governance.{xml,p7s}                  domain rules, signed
#   KEYSTORE/enclaves/NAME/{cert,key}.pem                   the enclave's identity
#   KEYSTORE/enclaves/NAME/{identity_ca,permissions_ca}.cert.pem, governance.p7s
#   KEYSTORE/enclaves/NAME/permissions.{xml,p7s}            what NAME may publish/read
#
# NAME "referee" gets the referee's permissions, NAME "watch" the live view's (read-only,
# no executed grasps); any other NAME is an agent id
# and gets an agent's permissions, publishing in partition NAME only. Existing
# CAs and enclaves are kept (idempotent); missing ones are added.
# Environment: COGRASP_KEYSTORE_DAYS (validity of new certificates, default 3650).
set -euo pipefail
if [ $# -lt 2 ]; then sed -n '2,17p' "$0" >&2; exit 2; fi
keystore="$1"; shift
days="${COGRASP_KEYSTORE_DAYS:-3650}"
name_pattern='^[A-Za-z0-9][A-Za-z0-9_.-]{0,63}$'
for name in "$@"; do
  if ! [[ "$name" =~ $name_pattern ]]; then
    echo "make_keystore.sh: name \"$name\" does not match [A-Za-z0-9][A-Za-z0-9_.-]{0,63}" >&2
    exit 2
  fi
done
command -v openssl >/dev/null || { echo "make_keystore.sh: openssl not found" >&2; exit 1; }

mkdir -p "$keystore/public" "$keystore/private" "$keystore/enclaves"
chmod 700 "$keystore/private"
# One writer at a time (run_experiments.sh --jobs runs several run_trial.sh at once).
exec 9>"$keystore/.lock"
flock 9
umask 077

# ECDSA P-256 self-signed CA: $1 = file stem, $2 = common name.
make_ca() {
  local stem="$1" cn="$2"
  [ -s "$keystore/public/$stem.cert.pem" ] && [ -s "$keystore/private/$stem.key.pem" ] && return 0
  openssl ecparam -name prime256v1 -genkey -noout -out "$keystore/private/$stem.key.pem"
  openssl req -new -x509 -sha256 -days "$days" -key "$keystore/private/$stem.key.pem" \
    -subj "/CN=$cn" -out "$keystore/public/$stem.cert.pem"\
    -addext "basicConstraints=critical,CA:TRUE" \
    -addext "keyUsage=critical,keyCertSign,cRLSign,digitalSignature"
  chmod 644 "$keystore/public/$stem.cert.pem"
}
make_ca identity_ca "cograsp identity CA"
make_ca permissions_ca "cograsp permissions CA"

# S/MIME signature by the permissions CA, the form Fast DDS's Access-Permissions reads.
sign() {
  openssl smime -sign -text -in "$1" -out "$2" -signer "$keystore/public/permissions_ca.cert.pem" \
    -inkey "$keystore/private/permissions_ca.key.pem"
  chmod 644 "$2"
}

topic_rule() {
  cat <<EOF
        <topic_rule>
          <topic_expression>rt/cograsp/*</topic_expression>
          <enable_discovery_protection>true</enable_discovery_protection>
          <enable_liveliness_protection>true</enable_liveliness_protection>
          <enable_read_access_control>true</enable_read_access_control>
          <enable_write_access_control>true</enable_write_access_control>
          <metadata_protection_kind>ENCRYPT</metadata_protection_kind>
          <data_protection_kind>ENCRYPT</data_protection_kind>
        </topic_rule>
EOF
}

governance="$keystore/enclaves/governance.xml"
if [ ! -s "$keystore/enclaves/governance.p7s" ]; then
  cat >"$governance" <<EOF
<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_governance.xsd">
  <domain_access_rules>
    <domain_rule>
      <domains><id_range><min>0</min><max>232</max></id_range></domains>
      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>
      <enable_join_access_control>true</enable_join_access_control>
      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>
      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>
      <rtps_protection_kind>SIGN</rtps_protection_kind>
      <topic_access_rules>
$(topic_rule)
      </topic_access_rules>
    </domain_rule>
  </domain_access_rules>
</dds>
EOF
  chmod 644 "$governance"
  sign "$governance" "$keystore/enclaves/governance.p7s"
fi

# <topics> block of topic names (without the rt/cograsp/ prefix).
topics() {
  echo "            <topics>"
  for t in "$@"; do echo "              <topic>rt/cograsp/$t</topic>"; done
  echo "            </topics>"
}

permissions_xml() {
  local name="$1" subject="$2"
  local not_before not_after
  not_before=$(date -u +%Y-%m-%dT%H:%M:%S)
  not_after=$(date -u -d "+$days days" +%Y-%m-%dT%H:%M:%S)
  cat <<EOF
<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_permissions.xsd">
  <permissions>
    <grant name="$name">
      <subject_name>$subject</subject_name>
      <validity><not_before>$not_before</not_before><not_after>$not_after</not_after></validity>
      <allow_rule>
        <domains><id_range><min>0</min><max>232</max></id_range></domains>
EOF
  if [ "$name" = watch ]; then
    # The live view (cograsp-watch): reads, never publishes; the executed grasps
    # (ground truth) stay the referee's alone.
    cat <<EOF
        <subscribe>
$(topics trial_spec trial_result agent_status hypotheses observation)
          <partitions><partition>*</partition></partitions>
        </subscribe>
EOF
  elif [ "$name" = referee ]; then
    cat <<EOF
        <publish>
$(topics trial_spec trial_result)
          <partitions><partition>referee</partition></partitions>
        </publish>
        <subscribe>
$(topics agent_status hypotheses executed_grasp)
          <partitions><partition>*</partition></partitions>
        </subscribe>
EOF
  else
    cat <<EOF
        <publish>
$(topics agent_status hypotheses executed_grasp observation)
          <partitions><partition>$name</partition></partitions>
        </publish>
        <subscribe>
$(topics trial_spec trial_result agent_status observation)
          <partitions><partition>*</partition></partitions>
        </subscribe>
EOF
  fi
  cat <<EOF
      </allow_rule>
      <default>DENY</default>
    </grant>
  </permissions>
</dds>
EOF
}

for name in "$@"; do
  dir="$keystore/enclaves/$name"
  if [ -s "$dir/cert.pem" ] && [ -s "$dir/key.pem" ] && [ -s "$dir/permissions.p7s" ]; then
    continue
  fi
  mkdir -p "$dir"
  openssl ecparam -name prime256v1 -genkey -noout -out "$dir/key.pem"
  openssl req -new -sha256 -key "$dir/key.pem" -subj "/CN=$name" -out "$dir/cert.csr"
  openssl x509 -req -sha256 -days "$days" -in "$dir/cert.csr" \
    -CA "$keystore/public/identity_ca.cert.pem" -CAkey "$keystore/private/identity_ca.key.pem" \
    -CAcreateserial -out "$dir/cert.pem" 2>/dev/null
  rm -f "$dir/cert.csr"
  cp "$keystore/public/identity_ca.cert.pem" "$keystore/public/permissions_ca.cert.pem" \
    "$keystore/enclaves/governance.p7s" "$dir/"
  permissions_xml "$name" "CN=$name" >"$dir/permissions.xml"
  sign "$dir/permissions.xml" "$dir/permissions.p7s"
  chmod 644 "$dir"/*.pem "$dir"/*.p7s "$dir/permissions.xml"
  chmod 600 "$dir/key.pem"
  echo "make_keystore.sh: enclave $name" >&2
done
rm -f "$keystore/public/identity_ca.cert.srl" "$keystore"/public/*.srl

#pragma once
/// @file
/// DDS Security (PKI-DH authentication, Access-Permissions, AES-GCM-GMAC) from
/// an SROS2-layout keystore (docs/security.md): which files an enclave holds,
/// a check of those files before a participant is made, and the participant
/// properties that turn the builtin plugins on.

#include <optional>
#include <string>
#include <vector>

#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>

namespace cograsp {
namespace dds {

/// Environment variable naming the keystore when --security is not given.
inline constexpr const char* kSecurityKeystoreEnv = "COGRASP_SECURITY_KEYSTORE";

/// Which keystore and enclave a participant authenticates with; an empty
/// keystore means plain DDS (no security plugins).
struct SecurityOptions {
  /// Keystore root (holds enclaves/<enclave>/); empty: security off.
  std::string keystore;
  /// Enclave name: "referee" or an agent id. It is also the only partition the
  /// participant's writers publish in (the permissions allow no other).
  std::string enclave;
  /// True when a keystore is set.
  bool enabled() const { return !keystore.empty(); }
};

/// The six files of one enclave, as paths.
struct EnclaveFiles {
  std::string identity_ca;     ///< enclaves/<e>/identity_ca.cert.pem
  std::string certificate;     ///< enclaves/<e>/cert.pem
  std::string private_key;     ///< enclaves/<e>/key.pem
  std::string permissions_ca;  ///< enclaves/<e>/permissions_ca.cert.pem
  std::string governance;      ///< enclaves/<e>/governance.p7s
  std::string permissions;     ///< enclaves/<e>/permissions.p7s
};

/// Paths of `options.enclave`'s files in `options.keystore`.
EnclaveFiles EnclavePaths(const SecurityOptions& options);

/// Checks an enclave before a participant is made with it: every file exists
/// and parses; both CA certificates and the identity certificate are within
/// their validity; the identity certificate is signed by identity_ca.cert.pem
/// and matches key.pem; governance.p7s and permissions.p7s carry a valid
/// signature of permissions_ca.cert.pem; the permissions name the certificate's
/// subject and are within their validity. Returns empty when all hold, else one
/// line "FILE: reason" naming the first bad file.
std::optional<std::string> CheckEnclave(const SecurityOptions& options);

/// Sets the DDS Security properties on `qos` (plugins and file:// URIs of the
/// enclave's files). No-op when `options` is not enabled.
void ApplySecurity(const SecurityOptions& options,
                   eprosima::fastdds::dds::DomainParticipantQos& qos);

/// Security every ParticipantOptions starts from in this process (like the
/// factory's default QoS): off until SetDefaultSecurity. Programs set it once
/// in main, before any participant is made.
SecurityOptions DefaultSecurity();
/// Replaces the process-wide default security.
void SetDefaultSecurity(const SecurityOptions& options);

/// The keystore for a program: `flag` when not empty, else the environment
/// variable COGRASP_SECURITY_KEYSTORE, else empty (security off).
std::string ResolveKeystore(const std::string& flag);

/// Resolves the keystore for `enclave`, checks the enclave and makes it the
/// process default. Returns the error line ("--security: FILE: reason") when
/// the check fails, empty when all is well or security is off.
std::optional<std::string> EnableSecurity(const std::string& keystore_flag,
                                          const std::string& enclave);

}  // namespace dds
}  // namespace cograsp

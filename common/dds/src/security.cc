#include "cograsp/dds/security.h"

#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <memory>
#include <mutex>
#include <sstream>
#include <sys/stat.h>

#include <openssl/bio.h>
#include <openssl/err.h>
#include <openssl/pem.h>
#include <openssl/pkcs7.h>
#include <openssl/x509.h>
#include <openssl/x509_vfy.h>

namespace cograsp {
namespace dds {

namespace {

struct BioFree {
  void operator()(BIO* p) const { BIO_free(p); }
};
struct X509Free {
  void operator()(X509* p) const { X509_free(p); }
};
struct KeyFree {
  void operator()(EVP_PKEY* p) const { EVP_PKEY_free(p); }
};
struct StoreFree {
  void operator()(X509_STORE* p) const { X509_STORE_free(p); }
};
struct StoreCtxFree {
  void operator()(X509_STORE_CTX* p) const { X509_STORE_CTX_free(p); }
};
struct Pkcs7Free {
  void operator()(PKCS7* p) const { PKCS7_free(p); }
};
using Bio = std::unique_ptr<BIO, BioFree>;
using Cert = std::unique_ptr<X509, X509Free>;
using Key = std::unique_ptr<EVP_PKEY, KeyFree>;
using Store = std::unique_ptr<X509_STORE, StoreFree>;
using StoreCtx = std::unique_ptr<X509_STORE_CTX, StoreCtxFree>;
using Pkcs7 = std::unique_ptr<PKCS7, Pkcs7Free>;

// A failed check: "FILE: reason".
struct Failure {
  std::string line;
};

[[noreturn]] void Fail(const std::string& path, const std::string& reason) {
  ERR_clear_error();
  throw Failure{path + ": " + reason};
}

void CheckReadable(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) Fail(path, "missing");
  if (!S_ISREG(st.st_mode)) Fail(path, "not a regular file");
  std::ifstream in(path);
  if (!in) Fail(path, "not readable");
}

Bio OpenFile(const std::string& path) {
  CheckReadable(path);
  Bio bio(BIO_new_file(path.c_str(), "r"));
  if (!bio) Fail(path, "not readable");
  return bio;
}

Cert ReadCertificate(const std::string& path) {
  Bio bio = OpenFile(path);
  Cert cert(PEM_read_bio_X509(bio.get(), nullptr, nullptr, nullptr));
  if (!cert) Fail(path, "not a PEM certificate");
  return cert;
}

void CheckValidity(const std::string& path, const X509* cert) {
  if (X509_cmp_current_time(X509_get0_notBefore(cert)) >= 0) Fail(path, "not yet valid");
  if (X509_cmp_current_time(X509_get0_notAfter(cert)) <= 0) Fail(path, "expired");
}

std::string SubjectOf(const X509* cert) {
  Bio out(BIO_new(BIO_s_mem()));
  X509_NAME_print_ex(out.get(), X509_get_subject_name(cert), 0, XN_FLAG_RFC2253);
  char* data = nullptr;
  long size = BIO_get_mem_data(out.get(), &data);
  return std::string(data, static_cast<std::size_t>(size));
}

Store StoreOf(const std::string& path, X509* ca) {
  Store store(X509_STORE_new());
  if (!store || X509_STORE_add_cert(store.get(), ca) != 1) Fail(path, "cannot be used as a CA");
  return store;
}

// The signed text of an S/MIME file whose signature verifies against `ca`.
std::string VerifiedContent(const std::string& path, X509* ca, const std::string& ca_path) {
  Bio in = OpenFile(path);
  BIO* detached = nullptr;
  Pkcs7 p7(SMIME_read_PKCS7(in.get(), &detached));
  Bio detached_owner(detached);
  if (!p7) Fail(path, "not an S/MIME signed document");
  Store store = StoreOf(ca_path, ca);
  Bio out(BIO_new(BIO_s_mem()));
  if (PKCS7_verify(p7.get(), nullptr, store.get(), detached, out.get(), PKCS7_TEXT) != 1) {
    const char* reason = ERR_reason_error_string(ERR_peek_last_error());
    const std::string why = reason != nullptr ? reason : "bad signature";
    Fail(path, "signature does not verify against " + ca_path + " (" + why +
                   "): tampered or signed by another CA");
  }
  char* data = nullptr;
  long size = BIO_get_mem_data(out.get(), &data);
  return std::string(data, static_cast<std::size_t>(size));
}

// Text between <tag> and </tag>, trimmed; empty when absent.
std::string Element(const std::string& xml, const std::string& tag) {
  const std::string open = "<" + tag + ">";
  const std::string close = "</" + tag + ">";
  std::size_t begin = xml.find(open);
  if (begin == std::string::npos) return {};
  begin += open.size();
  std::size_t end = xml.find(close, begin);
  if (end == std::string::npos) return {};
  std::string text = xml.substr(begin, end - begin);
  const char* space = " \t\r\n";
  std::size_t first = text.find_first_not_of(space);
  if (first == std::string::npos) return {};
  return text.substr(first, text.find_last_not_of(space) - first + 1);
}

// Parses "YYYY-MM-DDTHH:MM:SS" (UTC); false when malformed.
bool ParseUtc(const std::string& text, std::time_t* out) {
  std::tm tm{};
  int year = 0, month = 0;
  if (std::sscanf(text.c_str(), "%4d-%2d-%2dT%2d:%2d:%2d", &year, &month, &tm.tm_mday,
                  &tm.tm_hour, &tm.tm_min, &tm.tm_sec) != 6) {
    return false;
  }
  tm.tm_year = year - 1900;
  tm.tm_mon = month - 1;
  *out = timegm(&tm);
  return *out != static_cast<std::time_t>(-1);
}

void CheckPermissionsText(const std::string& path, const std::string& xml,
                          const std::string& subject) {
  const std::string named = Element(xml, "subject_name");
  if (named.empty()) Fail(path, "no <subject_name>");
  if (named != subject) {
    Fail(path, "grants \"" + named + "\", not the certificate's subject \"" + subject + "\"");
  }
  std::time_t not_before = 0, not_after = 0;
  if (!ParseUtc(Element(xml, "not_before"), &not_before) ||
      !ParseUtc(Element(xml, "not_after"), &not_after)) {
    Fail(path, "no valid <validity> (not_before/not_after)");
  }
  const std::time_t now = std::time(nullptr);
  if (now < not_before) Fail(path, "not yet valid");
  if (now > not_after) Fail(path, "expired");
}

void CheckEnclaveFiles(const EnclaveFiles& f) {
  Cert identity_ca = ReadCertificate(f.identity_ca);
  CheckValidity(f.identity_ca, identity_ca.get());
  Cert permissions_ca = ReadCertificate(f.permissions_ca);
  CheckValidity(f.permissions_ca, permissions_ca.get());

  Cert cert = ReadCertificate(f.certificate);
  CheckValidity(f.certificate, cert.get());
  Store store = StoreOf(f.identity_ca, identity_ca.get());
  StoreCtx ctx(X509_STORE_CTX_new());
  if (!ctx || X509_STORE_CTX_init(ctx.get(), store.get(), cert.get(), nullptr) != 1) {
    Fail(f.certificate, "cannot be verified");
  }
  if (X509_verify_cert(ctx.get()) != 1) {
    Fail(f.certificate, std::string("not accepted by ") + f.identity_ca + ": " +
                            X509_verify_cert_error_string(X509_STORE_CTX_get_error(ctx.get())));
  }

  Bio key_in = OpenFile(f.private_key);
  Key key(PEM_read_bio_PrivateKey(key_in.get(), nullptr, nullptr, nullptr));
  if (!key) Fail(f.private_key, "not a PEM private key (or encrypted)");
  if (X509_check_private_key(cert.get(), key.get()) != 1) {
    Fail(f.private_key, "does not match " + f.certificate);
  }

  const std::string governance =
      VerifiedContent(f.governance, permissions_ca.get(), f.permissions_ca);
  if (governance.find("<domain_access_rules>") == std::string::npos) {
    Fail(f.governance, "no <domain_access_rules>");
  }
  const std::string permissions =
      VerifiedContent(f.permissions, permissions_ca.get(), f.permissions_ca);
  CheckPermissionsText(f.permissions, permissions, SubjectOf(cert.get()));
}

std::mutex default_mutex;
SecurityOptions default_security;  // guarded by default_mutex

std::string FileUri(const std::string& path) {
  if (!path.empty() && path[0] == '/') return "file://" + path;
  char* absolute = ::realpath(path.c_str(), nullptr);
  if (absolute == nullptr) return "file://" + path;
  std::string uri = std::string("file://") + absolute;
  std::free(absolute);
  return uri;
}

}  // namespace

EnclaveFiles EnclavePaths(const SecurityOptions& options) {
  const std::string dir = options.keystore + "/enclaves/" + options.enclave + "/";
  EnclaveFiles f;
  f.identity_ca = dir + "identity_ca.cert.pem";
  f.certificate = dir + "cert.pem";
  f.private_key = dir + "key.pem";
  f.permissions_ca = dir + "permissions_ca.cert.pem";
  f.governance = dir + "governance.p7s";
  f.permissions = dir + "permissions.p7s";
  return f;
}

std::optional<std::string> CheckEnclave(const SecurityOptions& options) {
  if (!options.enabled()) return std::nullopt;
  struct stat st {};
  if (::stat(options.keystore.c_str(), &st) != 0 || !S_ISDIR(st.st_mode)) {
    return options.keystore + ": keystore directory missing";
  }
  const std::string dir = options.keystore + "/enclaves/" + options.enclave;
  if (options.enclave.empty() || ::stat(dir.c_str(), &st) != 0 || !S_ISDIR(st.st_mode)) {
    return dir + ": enclave missing (launch_scripts/make_keystore.sh " + options.keystore + " " +
           options.enclave + ")";
  }
  try {
    CheckEnclaveFiles(EnclavePaths(options));
  } catch (const Failure& failure) {
    return failure.line;
  }
  return std::nullopt;
}

void ApplySecurity(const SecurityOptions& options, eprosima::fastdds::dds::DomainParticipantQos& qos) {
  if (!options.enabled()) return;
  const EnclaveFiles f = EnclavePaths(options);
  auto& props = qos.properties().properties();
  auto set = [&props](const std::string& name, const std::string& value) {
    props.emplace_back(name, value);
  };
  set("dds.sec.auth.plugin", "builtin.PKI-DH");
  set("dds.sec.auth.builtin.PKI-DH.identity_ca", FileUri(f.identity_ca));
  set("dds.sec.auth.builtin.PKI-DH.identity_certificate", FileUri(f.certificate));
  set("dds.sec.auth.builtin.PKI-DH.private_key", FileUri(f.private_key));
  set("dds.sec.access.plugin", "builtin.Access-Permissions");
  set("dds.sec.access.builtin.Access-Permissions.permissions_ca", FileUri(f.permissions_ca));
  set("dds.sec.access.builtin.Access-Permissions.governance", FileUri(f.governance));
  set("dds.sec.access.builtin.Access-Permissions.permissions", FileUri(f.permissions));
  set("dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC");
}

SecurityOptions DefaultSecurity() {
  std::lock_guard<std::mutex> lock(default_mutex);
  return default_security;
}

void SetDefaultSecurity(const SecurityOptions& options) {
  std::lock_guard<std::mutex> lock(default_mutex);
  default_security = options;
}

std::string ResolveKeystore(const std::string& flag) {
  if (!flag.empty()) return flag;
  const char* env = std::getenv(kSecurityKeystoreEnv);
  return env != nullptr ? std::string(env) : std::string();
}

std::optional<std::string> EnableSecurity(const std::string& keystore_flag,
                                          const std::string& enclave) {
  SecurityOptions options;
  options.keystore = ResolveKeystore(keystore_flag);
  options.enclave = enclave;
  if (!options.enabled()) return std::nullopt;
  if (auto problem = CheckEnclave(options)) return "--security: " + *problem;
  SetDefaultSecurity(options);
  return std::nullopt;
}

}  // namespace dds
}  // namespace cograsp

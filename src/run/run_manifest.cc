#include "src/run/run_manifest.h"

#include <openssl/evp.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <system_error>

#include "src/base/files.h"
#include "src/base/input_error.h"
#include "src/scenario/scenario.h"

namespace safetrack {
namespace {

namespace fs = std::filesystem;
constexpr const char* kFormat = "safetrack-run/1";

struct DigestDeleter {
  void operator()(EVP_MD_CTX* context) const { EVP_MD_CTX_free(context); }
};

// Feeds chunks to SHA-256 through OpenSSL's EVP interface.
class Sha256 {
 public:
  Sha256() : context_(EVP_MD_CTX_new()) {
    if (!context_ ||
        EVP_DigestInit_ex(context_.get(), EVP_sha256(), nullptr) != 1) {
      throw std::runtime_error("OpenSSL: cannot start SHA-256");
    }
  }
  void Update(const void* data, std::size_t size) {
    if (EVP_DigestUpdate(context_.get(), data, size) != 1) {
      throw std::runtime_error("OpenSSL: SHA-256 update failed");
    }
  }
  std::string HexDigest() {
    unsigned char digest[EVP_MAX_MD_SIZE];
    unsigned int size = 0;
    if (EVP_DigestFinal_ex(context_.get(), digest, &size) != 1) {
      throw std::runtime_error("OpenSSL: SHA-256 final failed");
    }
    static const char kHex[] = "0123456789abcdef";
    std::string hex;
    for (unsigned int i = 0; i < size; ++i) {
      hex += kHex[digest[i] >> 4];
      hex += kHex[digest[i] & 15];
    }
    return hex;
  }

 private:
  std::unique_ptr<EVP_MD_CTX, DigestDeleter> context_;
};

struct FileCloser {
  void operator()(std::FILE* file) const { std::fclose(file); }
};

}  // namespace

std::string Sha256Hex(const std::string& bytes) {
  Sha256 sha;
  sha.Update(bytes.data(), bytes.size());
  return sha.HexDigest();
}

std::string Sha256OfFile(const std::string& path) {
  std::unique_ptr<std::FILE, FileCloser> file(std::fopen(path.c_str(), "rb"));
  if (!file) throw InputError(path + ": cannot read");
  Sha256 sha;
  std::vector<char> buffer(1 << 16);
  std::size_t got;
  while ((got = std::fread(buffer.data(), 1, buffer.size(), file.get())) > 0) {
    sha.Update(buffer.data(), got);
  }
  if (std::ferror(file.get())) throw InputError(path + ": read error");
  return sha.HexDigest();
}

std::string FormatRunManifest(const RunManifest& m) {
  nlohmann::ordered_json json;
  json["format"] = kFormat;
  json["safetrack"] = m.safetrack_version;
  json["command"] = m.command;
  json["scenario"] = m.scenario;
  json["controller"] = m.controller;
  json["seed"] = m.seed;
  json["scenario_sha256"] = m.scenario_sha256;
  nlohmann::ordered_json files = nlohmann::ordered_json::array();
  for (const ManifestFile& f : m.files) {
    files.push_back(
        {{"path", f.path}, {"bytes", f.bytes}, {"sha256", f.sha256}});
  }
  json["files"] = std::move(files);
  return json.dump(1) + "\n";
}

RunManifest ParseRunManifest(const std::string& text,
                             const std::string& source) {
  RunManifest m;
  try {
    const nlohmann::json json = nlohmann::json::parse(text);
    if (json.value("format", "") != kFormat) {
      throw InputError(source + ": not a safetrack run manifest (format \"" +
                       std::string(kFormat) + "\" expected)");
    }
    m.safetrack_version = json.at("safetrack").get<std::string>();
    m.command = json.at("command").get<std::vector<std::string>>();
    m.scenario = json.at("scenario").get<std::string>();
    m.controller = json.at("controller").get<std::string>();
    // Counts must be unsigned integers as written: nlohmann would convert
    // a float such as 2e106 without a check (undefined behaviour).
    auto unsigned_of = [&source](const nlohmann::json& value, const char* key) {
      if (!value.is_number_unsigned()) {
        throw InputError(source + ": " + key + ": expected an integer >= 0");
      }
      return value.get<std::uint64_t>();
    };
    m.seed = unsigned_of(json.at("seed"), "seed");
    m.scenario_sha256 = json.at("scenario_sha256").get<std::string>();
    for (const auto& f : json.at("files")) {
      ManifestFile file{f.at("path").get<std::string>(),
                        unsigned_of(f.at("bytes"), "files.bytes"),
                        f.at("sha256").get<std::string>()};
      // Paths stay inside the folder: a manifest never names ../ or /.
      const fs::path p(file.path);
      if (file.path.empty() || p.is_absolute() ||
          std::find(p.begin(), p.end(), "..") != p.end()) {
        throw InputError(source + ": file path \"" + file.path +
                         "\" leaves the run folder");
      }
      m.files.push_back(std::move(file));
    }
  } catch (const nlohmann::json::exception& error) {
    throw InputError(source + ": not a valid run manifest: " + error.what());
  }
  return m;
}

bool ReadRunManifest(const std::string& folder, RunManifest* manifest) {
  const fs::path path = fs::path(folder) / kRunManifestName;
  std::error_code error;
  if (!fs::exists(path, error)) return false;
  *manifest =
      ParseRunManifest(ReadFile(path.string(), 64u << 20), path.string());
  return true;
}

std::vector<std::string> BeginRunFolder(const std::string& folder) {
  std::vector<std::string> previous;
  RunManifest manifest;
  try {
    if (ReadRunManifest(folder, &manifest)) {
      for (const ManifestFile& f : manifest.files) previous.push_back(f.path);
    }
  } catch (const InputError&) {
    // A damaged manifest lists nothing we could trust to delete.
  }
  std::error_code error;
  fs::remove(fs::path(folder) / kRunManifestName, error);
  return previous;
}

void FinishRunFolder(const std::string& folder,
                     const std::vector<std::string>& previous,
                     const std::vector<std::string>& files,
                     RunManifest manifest) {
  const fs::path root(folder);
  for (const std::string& old : previous) {
    if (std::find(files.begin(), files.end(), old) != files.end()) continue;
    // A manifest planted with a path through a link to another folder
    // would otherwise remove a file there.
    if (!IsPlainPathInside(folder, old)) continue;
    std::error_code error;
    fs::remove(root / old, error);
    // Drop folders the stale files leave empty (frames/, figures/).
    fs::path parent = (root / old).parent_path();
    while (parent != root && fs::is_empty(parent, error) && !error) {
      fs::remove(parent, error);
      parent = parent.parent_path();
    }
  }
  manifest.files.clear();
  for (const std::string& relative : files) {
    const fs::path path = root / relative;
    std::error_code error;
    const std::uintmax_t bytes = fs::file_size(path, error);
    if (error) throw InputError(path.string() + ": missing after writing it");
    manifest.files.push_back({relative, bytes, Sha256OfFile(path.string())});
  }
  std::sort(manifest.files.begin(), manifest.files.end(),
            [](const ManifestFile& a, const ManifestFile& b) {
              return a.path < b.path;
            });
  manifest.files.erase(
      std::unique(manifest.files.begin(), manifest.files.end(),
                  [](const ManifestFile& a, const ManifestFile& b) {
                    return a.path == b.path;
                  }),
      manifest.files.end());
  WriteFileAtomically((root / kRunManifestName).string(),
                      FormatRunManifest(manifest));
}

namespace {

// The manifest's own fields must describe the files it lists: the hash of
// the scenario it names is that of its scenario.toml, whose name,
// controller and seed are the ones it states.
void CheckManifestFields(const std::string& folder, const RunManifest& manifest,
                         std::vector<std::string>* problems) {
  const auto scenario_file = std::find_if(
      manifest.files.begin(), manifest.files.end(),
      [](const ManifestFile& f) { return f.path == "scenario.toml"; });
  if (scenario_file == manifest.files.end()) return;
  if (scenario_file->sha256 != manifest.scenario_sha256) {
    problems->push_back(std::string(kRunManifestName) +
                        ": its scenario_sha256 is not the hash of the "
                        "scenario.toml it lists");
    return;
  }
  const std::string path = (fs::path(folder) / "scenario.toml").string();
  Scenario scenario = DefaultScenario();
  try {
    ApplyScenarioToml(ReadFile(path), path, folder, &scenario);
  } catch (const InputError& error) {
    problems->push_back(std::string("scenario.toml: ") + error.what());
    return;
  }
  auto disagree = [&](const char* what, const std::string& stated,
                      const std::string& found) {
    if (stated == found) return;
    problems->push_back(std::string(kRunManifestName) + " says " + what + " " +
                        stated + ", scenario.toml " + found);
  };
  disagree("scenario", manifest.scenario, scenario.name);
  disagree("controller", manifest.controller,
           std::string(ToString(scenario.controller)));
  disagree("seed", std::to_string(manifest.seed),
           std::to_string(scenario.seed));
}

}  // namespace

std::vector<std::string> VerifyRunFolder(const std::string& folder,
                                         const RunManifest& manifest) {
  std::vector<std::string> problems;
  for (const ManifestFile& f : manifest.files) {
    const fs::path path = fs::path(folder) / f.path;
    std::error_code error;
    const std::uintmax_t bytes = fs::file_size(path, error);
    if (error) {
      problems.push_back(f.path + ": missing");
    } else if (bytes != f.bytes) {
      problems.push_back(f.path + ": " + std::to_string(bytes) +
                         " bytes, the manifest says " +
                         std::to_string(f.bytes));
    } else if (Sha256OfFile(path.string()) != f.sha256) {
      problems.push_back(f.path + ": contents differ from the manifest");
    }
  }
  if (problems.empty()) CheckManifestFields(folder, manifest, &problems);
  return problems;
}

}  // namespace safetrack

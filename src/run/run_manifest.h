// run.json, the manifest of a run folder: which safetrack wrote it, with
// what command, scenario and seed, and every file of the run with its size
// and SHA-256. It is written last, after every other file is complete, and
// removed first when a new run starts in the folder, so a folder with a
// valid run.json is a complete run and one without is not (an interrupted
// or failed command, or a folder from another tool). `safetrack verify`
// checks a folder against it; sha256sum checks any single file.
//
//   {"format": "safetrack-run/1", "safetrack": "0.1.0",
//    "command": ["safetrack", "run", "--seed", "3"],
//    "scenario": "pr3", "controller": "cec", "seed": 3,
//    "scenario_sha256": "…",
//    "files": [{"path": "animation.gif", "bytes": 612345, "sha256": "…"}, …]}
#ifndef SAFETRACK_SRC_RUN_RUN_MANIFEST_H_
#define SAFETRACK_SRC_RUN_RUN_MANIFEST_H_

#include <cstdint>
#include <string>
#include <vector>

namespace safetrack {

inline constexpr const char* kRunManifestName = "run.json";

struct ManifestFile {
  std::string path;  // relative to the run folder, '/'-separated
  std::uint64_t bytes = 0;
  std::string sha256;  // lower-case hex
};

struct RunManifest {
  std::string safetrack_version;
  std::vector<std::string> command;
  std::string scenario;
  std::string controller;
  std::uint64_t seed = 0;
  std::string scenario_sha256;
  std::vector<ManifestFile> files;  // sorted by path
};

// SHA-256 of bytes, and of a file's contents (streamed; InputError naming
// the path if it cannot be read), as lower-case hex.
std::string Sha256Hex(const std::string& bytes);
std::string Sha256OfFile(const std::string& path);

std::string FormatRunManifest(const RunManifest& manifest);
// Throws InputError naming `source` and what is wrong.
RunManifest ParseRunManifest(const std::string& text,
                             const std::string& source);

// Reads folder/run.json; false if there is none (InputError if it is bad).
bool ReadRunManifest(const std::string& folder, RunManifest* manifest);

// Starts a run in `folder`: removes its run.json, so the folder reads as
// incomplete until FinishRunManifest, and returns the files the previous
// run listed (empty if there was none or it was unreadable).
std::vector<std::string> BeginRunFolder(const std::string& folder);

// Ends a run: removes the files `previous` lists that this run did not
// write (so a folder never mixes two runs; files the previous run did not
// list are never touched), hashes `files` (relative paths) and writes
// run.json atomically, last.
void FinishRunFolder(const std::string& folder,
                     const std::vector<std::string>& previous,
                     const std::vector<std::string>& files,
                     RunManifest manifest);

// What is wrong with a folder against its manifest: one line per missing
// file, size or hash mismatch. Empty means complete and unchanged.
std::vector<std::string> VerifyRunFolder(const std::string& folder,
                                         const RunManifest& manifest);

}  // namespace safetrack

#endif  // SAFETRACK_SRC_RUN_RUN_MANIFEST_H_

#pragma once
// Prepared beds on disk (docs/scenarios.md "Beds"): the settled packing a run starts
// from, saved with the run (bed.bin), reusable with --bed FILE, and cached under a
// hash of the preparation's keys so that a second run with the same preparation
// starts at once.
//
// Format: a text header, then the particles as little-endian binary records.
//   dilatant-bed <format>
//   scenario <name>
//   keys <n>            then n lines "key = value" (the preparation's keys, sorted)
//   domain <lo xyz> <hi xyz> <periodic xyz>   (hex floats, 0/1)
//   particles <n> <checksum of the records, 16 hex digits>
//   <n records: int64 id, int32 group, int32 material, 12 doubles x y z vx vy vz wx wy wz r m>
#include <cstdint>
#include <string>
#include <vector>

#include "dilatant/config/config.hpp"
#include "dilatant/scenarios/scenario.hpp"

namespace dilatant {

/// Bumped whenever a preparation protocol or this format changes: older beds (and
/// their cache entries) are then refused or prepared anew.
constexpr int bed_format_version = 1;

/// "key = value" lines of the preparation's keys, sorted: what a bed is valid for.
std::string bed_keys_text(const Config& config, const std::vector<std::string>& keys);

/// 64-bit FNV-1a of the format version, the scenario and the keys' text.
uint64_t bed_hash(const std::string& scenario, const std::string& keys_text);

struct BedFile {
  std::string scenario, keys_text;
  Bed bed;
};

/// Writes atomically (path.tmp.PID, then rename). Throws IoError.
void write_bed(const std::string& path, const std::string& scenario, const std::string& keys_text, const Bed& bed);
/// Throws InputError naming the file and what is wrong with it.
BedFile read_bed(const std::string& path);

/// Empty when the bed was prepared with the same keys for the same scenario;
/// otherwise a message naming the keys that differ.
std::string bed_mismatch(const BedFile& file, const std::string& scenario, const std::string& keys_text);

/// $DILATANT_CACHE_DIR, else $HOME/.cache/dilatant, else "" (no cache).
std::string bed_cache_dir();
/// <cache dir>/beds/<scenario>-<hash>.bin
std::string bed_cache_path(const std::string& cache_dir, const std::string& scenario, const std::string& keys_text);

}  // namespace dilatant

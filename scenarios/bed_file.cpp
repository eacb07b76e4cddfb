#include "dilatant/scenarios/bed_file.hpp"

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <system_error>
#include <type_traits>
#include <unistd.h>
#include <utility>

#include "dilatant/common/error.hpp"
#include "dilatant/common/vec3.hpp"
#include "dilatant/engine/domain.hpp"
#include "dilatant/engine/particle_store.hpp"

namespace dilatant {

namespace {

uint64_t fnv1a(const void* data, std::size_t n, uint64_t h = 14695981039346656037ull) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t k = 0; k < n; ++k) h = (h ^ p[k]) * 1099511628211ull;
  return h;
}

std::string hex64(uint64_t v) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(v));
  return buf;
}

std::string hexfloat(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%a", v);
  return buf;
}

// One particle on disk: 8 + 4 + 4 + 12 * 8 = 112 bytes, little-endian (x86-64, arm64).
struct Record {
  int64_t id;
  int32_t group, material;
  double v[12];
};
static_assert(sizeof(Record) == 112, "bed records are 112 bytes");

std::map<std::string, std::string> parse_keys(const std::string& text) {
  std::map<std::string, std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    const auto eq = line.find(" = ");
    if (eq != std::string::npos) out[line.substr(0, eq)] = line.substr(eq + 3);
  }
  return out;
}

}  // namespace

std::vector<std::string> common_bed_keys(const Config& config, const std::string& section,
                                         const std::vector<std::string>& except) {
  std::vector<std::string> keys{"numerics.timestep", "numerics.skin", "run.seed"};
  for (const auto& [name, key] : config.keys()) {
    const bool common = name.rfind("particles.", 0) == 0 || name.rfind("material.", 0) == 0 ||
                        name.rfind("contact.", 0) == 0;
    const bool own = name.rfind(section + ".", 0) == 0 &&
                     std::find(except.begin(), except.end(), name) == except.end();
    if (common || own) keys.push_back(name);
  }
  return keys;
}

std::string bed_keys_text(const Config& config, const std::vector<std::string>& keys) {
  std::vector<std::string> sorted = keys;
  std::sort(sorted.begin(), sorted.end());
  sorted.erase(std::unique(sorted.begin(), sorted.end()), sorted.end());
  std::string out;
  for (const std::string& k : sorted) out += k + " = " + to_toml_value(config.value(k)) + "\n";
  return out;
}

uint64_t bed_hash(const std::string& scenario, const std::string& keys_text) {
  const std::string s = "dilatant-bed " + std::to_string(bed_format_version) + "\n" + scenario + "\n" + keys_text;
  return fnv1a(s.data(), s.size());
}

void write_bed(const std::string& path, const std::string& scenario, const std::string& keys_text, const Bed& bed) {
  std::vector<Record> records(bed.particles.size());
  for (std::size_t n = 0; n < records.size(); ++n) {
    const ParticleInit& p = bed.particles[n];
    Record& r = records[n];
    std::memset(&r, 0, sizeof r);
    r.id = p.id;
    r.group = static_cast<int32_t>(p.group);
    r.material = p.material;
    const double v[12] = {p.position.x, p.position.y, p.position.z, p.velocity.x, p.velocity.y, p.velocity.z,
                          p.angular_velocity.x, p.angular_velocity.y, p.angular_velocity.z, p.radius, p.mass, 0};
    std::copy(v, v + 12, r.v);
  }
  const std::size_t bytes = records.size() * sizeof(Record);
  std::ostringstream head;
  const Domain& d = bed.domain;
  head << "dilatant-bed " << bed_format_version << "\nscenario " << scenario << "\nkeys "
       << std::count(keys_text.begin(), keys_text.end(), '\n') << "\n"
       << keys_text << "domain";
  for (int a = 0; a < 3; ++a) head << ' ' << hexfloat(d.lo_of(a));
  for (int a = 0; a < 3; ++a) head << ' ' << hexfloat(d.hi_of(a));
  for (int a = 0; a < 3; ++a) head << ' ' << (d.periodic[a] ? 1 : 0);
  head << "\nparticles " << records.size() << ' ' << hex64(fnv1a(records.data(), bytes)) << "\n";
  // A name of this process's own: two runs caching the same bed at once each rename a whole file.
  const std::string tmp = path + ".tmp." + std::to_string(static_cast<long long>(::getpid()));
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    const std::string h = head.str();
    out.write(h.data(), static_cast<std::streamsize>(h.size()));
    out.write(reinterpret_cast<const char*>(records.data()), static_cast<std::streamsize>(bytes));
    if (!out.flush()) throw IoError(tmp + ": cannot write the bed");
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) throw IoError(path + ": cannot rename the bed into place: " + ec.message());
}

BedFile read_bed(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open the bed file");
  auto fail = [&](const std::string& what) { return InputError(path + ": not a usable bed file: " + what); };
  std::string word, line;
  int version = 0;
  if (!(in >> word >> version) || word != "dilatant-bed") throw fail("no 'dilatant-bed' header");
  if (version != bed_format_version)
    throw fail("format " + std::to_string(version) + ", this dilatant reads format " +
               std::to_string(bed_format_version) + " (prepare the bed again)");
  BedFile f;
  std::size_t nkeys = 0;
  if (!(in >> word >> f.scenario) || word != "scenario") throw fail("no scenario line");
  if (!(in >> word >> nkeys) || word != "keys") throw fail("no keys line");
  std::getline(in, line);
  for (std::size_t k = 0; k < nkeys; ++k) {
    if (!std::getline(in, line)) throw fail("the key list is cut short");
    f.keys_text += line + "\n";
  }
  if (!(in >> word) || word != "domain") throw fail("no domain line");
  std::string lo[3], hi[3];
  int periodic[3] = {0, 0, 0};
  for (auto& s : lo) in >> s;
  for (auto& s : hi) in >> s;
  for (int& p : periodic) in >> p;
  std::size_t count = 0;
  std::string checksum;
  if (!(in >> word >> count >> checksum) || word != "particles") throw fail("no particles line");
  in.get();  // the newline before the records
  std::vector<Record> records(count);
  const std::size_t bytes = count * sizeof(Record);
  if (!in.read(reinterpret_cast<char*>(records.data()), static_cast<std::streamsize>(bytes)))
    throw fail("the particle records are cut short");
  if (hex64(fnv1a(records.data(), bytes)) != checksum) throw fail("the particle records' checksum does not match");
  Domain& d = f.bed.domain;
  d.lo = {std::strtod(lo[0].c_str(), nullptr), std::strtod(lo[1].c_str(), nullptr), std::strtod(lo[2].c_str(), nullptr)};
  d.hi = {std::strtod(hi[0].c_str(), nullptr), std::strtod(hi[1].c_str(), nullptr), std::strtod(hi[2].c_str(), nullptr)};
  d.periodic = {periodic[0] != 0, periodic[1] != 0, periodic[2] != 0};
  f.bed.particles.resize(count);
  for (std::size_t n = 0; n < count; ++n) {
    const Record& r = records[n];
    if (r.group != 0 && r.group != 1) throw fail("particle " + std::to_string(r.id) + " has no valid group");
    ParticleInit& p = f.bed.particles[n];
    p.id = r.id;
    p.group = static_cast<Group>(r.group);
    p.material = r.material;
    p.position = {r.v[0], r.v[1], r.v[2]};
    p.velocity = {r.v[3], r.v[4], r.v[5]};
    p.angular_velocity = {r.v[6], r.v[7], r.v[8]};
    p.radius = r.v[9];
    p.mass = r.v[10];
  }
  return f;
}

std::string bed_mismatch(const BedFile& file, const std::string& scenario, const std::string& keys_text) {
  if (file.scenario != scenario) return "it was prepared by " + file.scenario + ", not " + scenario;
  if (file.keys_text == keys_text) return "";
  const auto had = parse_keys(file.keys_text), want = parse_keys(keys_text);
  std::string out;
  for (const auto& [k, v] : want) {
    const auto it = had.find(k);
    if (it == had.end()) out += (out.empty() ? "" : "; ") + k + " is not in the bed";
    else if (it->second != v) out += (out.empty() ? "" : "; ") + k + " = " + it->second + " in the bed, " + v + " here";
  }
  for (const auto& [k, v] : had)
    if (!want.count(k)) out += (out.empty() ? "" : "; ") + k + " is in the bed but not a preparation key here";
  return out;
}

std::string bed_cache_dir() {
  if (const char* env = std::getenv("DILATANT_CACHE_DIR"); env && *env) return env;
  if (const char* home = std::getenv("HOME"); home && *home) return std::string(home) + "/.cache/dilatant";
  return "";
}

std::string bed_cache_path(const std::string& cache_dir, const std::string& scenario, const std::string& keys_text) {
  return (std::filesystem::path(cache_dir) / "beds" / (scenario + "-" + hex64(bed_hash(scenario, keys_text)) + ".bin"))
      .string();
}

}  // namespace dilatant

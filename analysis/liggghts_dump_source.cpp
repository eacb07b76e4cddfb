// LIGGGHTS/LAMMPS text dumps as analysis frames: `dump custom` particles (columns by
// name) and `dump local` pair contacts of compute pair/gran/local (columns by the
// compute's keywords). Frames are found by an index of each file's ITEM: TIMESTEP
// lines and parsed when read.
#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <fstream>
#include <initializer_list>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "dilatant/analysis/frame_source.hpp"
#include "dilatant/analysis/periodic_box.hpp"
#include "dilatant/common/constants.hpp"
#include "dilatant/common/text_number.hpp"
#include "dilatant/io/frame.hpp"
#include "dilatant/io/frame_reader.hpp"
#include "dilatant/io/run_metadata.hpp"

namespace dilatant::analysis {

namespace {

using text::fail;

std::vector<std::string> words(const std::string& text) {
  std::istringstream s(text);
  std::vector<std::string> out;
  for (std::string w; s >> w;) out.push_back(w);
  return out;
}

// One snapshot of a dump file: its header and the rows of its ITEM: ATOMS/ENTRIES.
struct Snapshot {
  std::int64_t step = 0;
  io::Domain box;
  std::vector<std::string> columns;
  std::vector<std::vector<std::string>> rows;
  std::size_t first_row_line = 0;
};

// The TIMESTEP lines of a dump file: step -> (byte offset, line number).
class DumpFile {
 public:
  DumpFile(std::string path, const char* kind) : path_(std::move(path)), kind_(kind) {
    std::ifstream in(path_);
    if (!in) throw std::runtime_error(path_ + ": cannot open " + kind_ + " dump");
    std::string text;
    std::size_t line = 0;
    for (std::streamoff at = in.tellg(); std::getline(in, text); at = in.tellg()) {
      ++line;
      if (text.rfind("ITEM: TIMESTEP", 0) != 0) continue;
      if (!std::getline(in, text)) fail(path_, line, "file ends before the timestep");
      ++line;
      const auto step = static_cast<std::int64_t>(text::number(path_, line, text));
      if (!steps_.empty() && step <= steps_.back()) fail(path_, line, "timestep " + text + " does not increase");
      steps_.push_back(step);
      where_[step] = {at, line - 1};
    }
    if (steps_.empty()) throw std::runtime_error(path_ + ": no 'ITEM: TIMESTEP' found: not a LIGGGHTS/LAMMPS dump");
  }

  const std::vector<std::int64_t>& steps() const { return steps_; }
  const std::string& path() const { return path_; }

  // `count_item` is "NUMBER OF ATOMS" or "NUMBER OF ENTRIES", `rows_item` "ATOMS" or "ENTRIES".
  Snapshot read(std::int64_t step, const char* count_item, const char* rows_item) const {
    const auto [at, first_line] = where_.at(step);
    std::ifstream in(path_);
    in.seekg(at);
    Snapshot s;
    s.step = step;
    std::string text;
    std::size_t line = first_line - 1, count = 0;
    bool have_count = false;
    auto next = [&](const std::string& what) {
      if (!std::getline(in, text)) fail(path_, line, "file ends before " + what);
      ++line;
    };
    next("the snapshot");  // ITEM: TIMESTEP
    next("the timestep");
    for (;;) {
      next(std::string("'ITEM: ") + rows_item + "'");
      if (text.rfind(std::string("ITEM: ") + count_item, 0) == 0) {
        next("the count");
        count = static_cast<std::size_t>(text::number(path_, line, words(text).at(0)));
        have_count = true;
      } else if (text.rfind("ITEM: BOX BOUNDS", 0) == 0) {
        const std::vector<std::string> flags = words(text.substr(16));
        for (std::size_t a = 0; a < 3; ++a) {
          s.box.periodic[a] = a < flags.size() ? flags[a] == "pp" : 1;
          next("the box bounds");
          const std::vector<std::string> b = words(text);
          if (b.size() < 2) fail(path_, line, "expected two box bounds");
          if (b.size() > 2) fail(path_, line, "triclinic boxes (xy xz yz) are not supported");
          s.box.lo[a] = text::number(path_, line, b[0]);
          s.box.hi[a] = text::number(path_, line, b[1]);
        }
      } else if (text.rfind(std::string("ITEM: ") + rows_item, 0) == 0) {
        if (!have_count) fail(path_, line, std::string("no 'ITEM: ") + count_item + "' before this");
        s.columns = words(text.substr(6 + std::string(rows_item).size()));
        s.first_row_line = line + 1;
        for (std::size_t n = 0; n < count; ++n) {
          next("all " + std::to_string(count) + " rows are listed");
          s.rows.push_back(words(text));
          if (s.rows.back().size() != s.columns.size())
            fail(path_, line, "row has " + std::to_string(s.rows.back().size()) + " values, the header " +
                                  std::to_string(s.columns.size()) + " columns");
        }
        return s;
      } else if (text.rfind("ITEM: TIMESTEP", 0) == 0) {
        fail(path_, line, std::string("snapshot without 'ITEM: ") + rows_item + "': is this a " + kind_ + " dump?");
      }
    }
  }

 private:
  std::string path_;
  const char* kind_;
  std::vector<std::int64_t> steps_;
  std::map<std::int64_t, std::pair<std::streamoff, std::size_t>> where_;
};

io::Vec3 vec(const Eigen::Vector3d& v) { return {v[0], v[1], v[2]}; }

class LiggghtsDumpSource : public FrameSource {
 public:
  LiggghtsDumpSource(const std::string& particles, const DumpInput& input)
      : particles_(particles, "particle"), input_(input) {
    if (!input.contacts.empty()) contacts_.emplace(input.contacts, "contact (dump local)");
    for (std::int64_t s : particles_.steps()) {
      if (!contacts_ || std::binary_search(contacts_->steps().begin(), contacts_->steps().end(), s))
        steps_.push_back(s);
    }
    if (steps_.empty())
      throw std::runtime_error(particles + " and " + input.contacts + ": no timestep is in both dumps");
    const io::Frame first = read(steps_.front(), {});
    // The material density and mean diameter the analysis needs (I, the cutoff): from
    // the free particles, density as total mass over total volume.
    double mass = 0, volume = 0, diameters = 0, free = 0;
    for (std::size_t i = 0; i < first.particle_count(); ++i) {
      if (first.group[i] != io::group_free) continue;
      const double r = first.radius[i];
      mass += first.mass[i];
      volume += 4.0 / 3.0 * pi * r * r * r;
      diameters += 2 * r;
      free += 1;
    }
    if (free == 0) throw std::runtime_error(particles + ": no free particles (all types are --wall-types)");
    meta_.scenario = "liggghts_dump";
    meta_.config = "# from " + particles + (input.contacts.empty() ? "" : " and " + input.contacts) + "\n";
    meta_.domain = box_;
    meta_.domain.density = mass / volume;
    meta_.domain.mean_diameter = diameters / free;
  }

  const io::RunMetadata& metadata() const override { return meta_; }
  const std::vector<std::int64_t>& steps() const override { return steps_; }

  io::Frame read(std::int64_t step, const io::FrameParts& parts) const override {
    const Snapshot s = particles_.read(step, "NUMBER OF ATOMS", "ATOMS");
    io::Frame f = particle_frame(s);
    if (contacts_ && parts.contacts) add_contacts(f);
    return f;
  }

 private:
  io::Frame particle_frame(const Snapshot& s) const {
    const std::string& path = particles_.path();
    if (box_.hi[0] == box_.lo[0]) box_ = s.box;
    std::map<std::string, std::size_t> col;
    for (std::size_t c = 0; c < s.columns.size(); ++c) col[s.columns[c]] = c;
    const std::size_t header = s.first_row_line - 1;
    for (const char* need : {"id", "type", "x", "y", "z", "vx", "vy", "vz", "mass"})
      if (!col.count(need))
        fail(path, header, std::string("ITEM: ATOMS has no '") + need +
                               "' column (the analysis needs id type x y z vx vy vz radius mass)");
    if (!col.count("radius") && !col.count("diameter"))
      fail(path, header, "ITEM: ATOMS has neither a 'radius' nor a 'diameter' column");
    const PeriodicBox box = PeriodicBox::from_domain(s.box);
    const bool omega = col.count("omegax") && col.count("omegay") && col.count("omegaz");
    std::vector<std::size_t> order(s.rows.size());
    std::vector<std::int64_t> ids(s.rows.size());
    for (std::size_t n = 0; n < s.rows.size(); ++n) {
      order[n] = n;
      ids[n] = static_cast<std::int64_t>(text::number(path, s.first_row_line + n, s.rows[n][col["id"]]));
    }
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return ids[a] < ids[b]; });
    io::Frame f;
    f.step = s.step;
    const std::set<int> walls(input_.wall_types.begin(), input_.wall_types.end());
    for (std::size_t n : order) {
      const std::size_t line = s.first_row_line + n;
      const auto& row = s.rows[n];
      auto get = [&](const char* key) { return text::number(path, line, row[col.at(key)]); };
      if (!f.id.empty() && f.id.back() == ids[n]) fail(path, line, "atom id " + row[col["id"]] + " appears twice");
      f.id.push_back(ids[n]);
      // LIGGGHTS wraps positions only at reneighbouring: wrap them here.
      f.position.push_back(vec(box.wrap({get("x"), get("y"), get("z")})));
      f.velocity.push_back({get("vx"), get("vy"), get("vz")});
      f.angular_velocity.push_back(omega ? io::Vec3{get("omegax"), get("omegay"), get("omegaz")} : io::Vec3{0, 0, 0});
      f.radius.push_back(col.count("radius") ? get("radius") : 0.5 * get("diameter"));
      f.mass.push_back(get("mass"));
      if (!(f.radius.back() > 0) || !(f.mass.back() > 0))
        fail(path, line, "atom id " + row[col["id"]] + " needs a positive radius and mass");
      f.group.push_back(walls.count(static_cast<int>(get("type"))) ? io::group_kinematic : io::group_free);
    }
    return f;
  }

  void add_contacts(io::Frame& f) const {
    const std::string& path = contacts_->path();
    const Snapshot s = contacts_->read(f.step, "NUMBER OF ENTRIES", "ENTRIES");
    const PairLocalColumns c = pair_local_columns(input_.contact_keywords, s.columns.size(), path);
    const PeriodicBox box = PeriodicBox::from_domain(s.box);
    std::map<std::int64_t, std::size_t> index;
    for (std::size_t i = 0; i < f.id.size(); ++i) index[f.id[i]] = i;
    std::set<std::pair<std::int64_t, std::int64_t>> seen;
    for (std::size_t n = 0; n < s.rows.size(); ++n) {
      const std::size_t line = s.first_row_line + n;
      const auto& row = s.rows[n];
      auto at = [&](long k) { return text::number(path, line, row[static_cast<std::size_t>(k)]); };
      const auto i = static_cast<std::int64_t>(at(c.id)), j = static_cast<std::int64_t>(at(c.id + 1));
      const auto at_i = index.find(i), at_j = index.find(j);
      if (at_i == index.end() || at_j == index.end())
        fail(path, line, "contact of atom ids " + std::to_string(i) + " and " + std::to_string(j) +
                             ", not both in the particle dump at step " + std::to_string(f.step));
      // A pair is counted once even if a code lists it from both sides.
      if (!seen.insert({std::min(i, j), std::max(i, j)}).second) continue;
      Eigen::Vector3d branch;
      if (c.pos >= 0) {  // x_i - x_j as the code formed it (j may be a periodic image)
        branch = {at(c.pos) - at(c.pos + 3), at(c.pos + 1) - at(c.pos + 4), at(c.pos + 2) - at(c.pos + 5)};
      } else {
        const io::Vec3 &a = f.position[at_i->second], &b = f.position[at_j->second];
        branch = box.minimum_image({a[0] - b[0], a[1] - b[1], a[2] - b[2]});
      }
      f.contact_ids.push_back({i, j});
      f.contact_force.push_back({at(c.force), at(c.force + 1), at(c.force + 2)});  // on i from j
      f.contact_branch.push_back(vec(branch));
    }
  }

  DumpFile particles_;
  std::optional<DumpFile> contacts_;
  DumpInput input_;
  std::vector<std::int64_t> steps_;
  io::RunMetadata meta_;
  mutable io::Domain box_;  // the first snapshot's box
};

class FrameFileSource : public FrameSource {
 public:
  explicit FrameFileSource(const std::string& path) : reader_(path) {}
  const io::RunMetadata& metadata() const override { return reader_.metadata(); }
  const std::vector<std::int64_t>& steps() const override { return reader_.steps(); }
  io::Frame read(std::int64_t step, const io::FrameParts& parts) const override { return reader_.read(step, parts); }

 private:
  io::FrameReader reader_;
};

}  // namespace

PairLocalColumns pair_local_columns(const std::vector<std::string>& keywords_given, std::size_t columns,
                                    const std::string& path) {
  std::vector<std::string> keywords = keywords_given;
  if (keywords.empty()) {
    switch (columns) {
      case 6: keywords = {"id", "force"}; break;
      case 9: keywords = {"id", "force", "contactPoint"}; break;
      case 12: keywords = {"pos", "id", "force"}; break;
      case 15: keywords = {"pos", "id", "force", "contactPoint"}; break;
      default:
        throw std::runtime_error(path + ": " + std::to_string(columns) +
                                 " columns per contact; give the compute pair/gran/local keywords "
                                 "(--contact-keywords, e.g. \"pos vel id force\") unless they are "
                                 "'id force' (6), 'id force contactPoint' (9), 'pos id force' (12) or "
                                 "'pos id force contactPoint' (15)");
    }
  }
  // LIGGGHTS 3.8's fixed order and widths (compute_pair_gran_local.cpp; checked against
  // /usr/bin/liggghts): the keywords' order in the input script does not matter.
  static const std::vector<std::pair<std::string, std::size_t>> layout = {
      {"pos", 6},    {"vel", 6},         {"id", 3},          {"force", 3},          {"force_normal", 3},
      {"force_tangential", 3}, {"torque", 3}, {"history", 3}, {"contactArea", 1}, {"delta", 1},
      {"heatFlux", 1}, {"contactPoint", 3}};
  std::set<std::string> wanted;
  for (const std::string& k : keywords) {
    if (std::none_of(layout.begin(), layout.end(), [&](const auto& l) { return l.first == k; }))
      throw std::runtime_error(path + ": '" + k + "' is not a compute pair/gran/local keyword (pos vel id force "
                               "force_normal force_tangential torque history contactArea delta heatFlux contactPoint)");
    wanted.insert(k);
  }
  if (!wanted.count("id") || !wanted.count("force"))
    throw std::runtime_error(path + ": the contact dump needs the compute's 'id' and 'force' values");
  PairLocalColumns c;
  for (const auto& [name, width] : layout) {
    if (!wanted.count(name)) continue;
    const long at = static_cast<long>(c.count);
    if (name == "pos") c.pos = at;
    if (name == "id") c.id = at;
    if (name == "force") c.force = at;
    if (name == "contactPoint") c.contact_point = at;
    c.count += width;
  }
  if (c.count != columns)
    throw std::runtime_error(path + ": " + std::to_string(columns) + " columns per contact, but the keywords give " +
                             std::to_string(c.count) + " (history counted as 3 values, as for tangential history)");
  return c;
}

bool is_hdf5_file(const std::string& path) {
  char magic[8] = {};
  std::ifstream(path, std::ios::binary).read(magic, sizeof(magic));
  return std::string(magic, sizeof(magic)) == std::string("\x89HDF\r\n\x1a\n", 8);
}

std::unique_ptr<FrameSource> open_frame_file(const std::string& path) {
  return std::make_unique<FrameFileSource>(path);
}

std::unique_ptr<FrameSource> open_liggghts_dumps(const std::string& particles, const DumpInput& input) {
  return std::make_unique<LiggghtsDumpSource>(particles, input);
}

}  // namespace dilatant::analysis

#include "workloads.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <initializer_list>

#include <unistd.h>

#include "dilatant/common/vec3.hpp"
#include "dilatant/engine/domain.hpp"
#include "dilatant/engine/error.hpp"
#include "dilatant/engine/particle_store.hpp"
#include "dilatant/engine/wall.hpp"
#include "dilatant/kernels/material.hpp"
#include "dilatant/scenarios/box.hpp"
#include "dilatant/scenarios/hopper.hpp"
#include "dilatant/scenarios/lammps_dump.hpp"
#include "dilatant/scenarios/particle_wall_cell.hpp"
#include "dilatant/scenarios/progress.hpp"

#ifndef DILATANT_BENCH_CACHE_DIR
#define DILATANT_BENCH_CACHE_DIR "bench-cache"
#endif

namespace dilatant::bench {

namespace {

namespace fs = std::filesystem;

// Bumped when what a cached state means changes (geometry, warm-up): older files are remade.
constexpr int64_t cache_version = 1;

struct Recipe {
  const char* name;
  std::size_t count;
  double warm_up;           // s of the run itself before the state is cached (after the scenario's build)
  int steps_per_iteration;  // timed chunk (dilatant_bench times 10)
  const char* estimate;     // preparation time, for the message
};

// Warm-ups: the shear cell's height settles within ~10 ms and the gravity cell's
// flowing layer forms within 20 ms (docs/scenarios.md); the chute runs 20 ms after its
// own 50 ms preparation; the hopper's discharge rate holds steady from 0.1 s on.
const Recipe recipes[] = {
    {"shear_cell", 7400, 0.02, 200, "about 2 min on 2 cores"},
    {"shear_cell_gravity", 7400, 0.02, 200, "about 2 min on 2 cores"},
    {"chute", 7400, 0.02, 200, "about 3 min on 2 cores"},
    {"hopper", 53125, 0.1, 50, "about 20-40 min on 2 cores: the scenario's fill settles for ~0.4 s, then 0.1 s of discharge"},
    {"box_planar", 7400, 0.0, 200, "about 1 min on 2 cores"},
};

const Recipe& recipe(const std::string& name) {
  for (const Recipe& r : recipes)
    if (name == r.name) return r;
  std::string known;
  for (const Recipe& r : recipes) known += std::string(known.empty() ? "" : ", ") + r.name;
  throw SimulationError("unknown workload '" + name + "' (known: " + known + ")");
}

std::unique_ptr<Scenario> make_scenario(const std::string& name) {
  if (name == "shear_cell") return make_particle_wall_cell(CellKind::shear_cell);
  if (name == "shear_cell_gravity") return make_particle_wall_cell(CellKind::shear_cell_gravity);
  if (name == "chute") return make_particle_wall_cell(CellKind::chute);
  if (name == "hopper") return make_hopper();
  return make_box();
}

// box_planar's bed: 7400 spheres inserted into 9.6 x 9.6 x 100 mm (volume fraction 0.22),
// periodic in x and y, planes at z = 0 and z = 100 mm, settled under gravity.
constexpr double box_length = 9.6e-3, box_insert_height = 0.1, box_fast_gravity = 100, box_gravity = 9.81;
constexpr double box_lid_velocity = 1.0;

Config make_config(const std::string& name, Scenario& s, int threads) {
  Config c;
  add_common_keys(c);
  s.add_keys(c);
  c.assign_value("run.threads", int64_t{threads}, "dilatant_bench");
  if (name == "box_planar") {
    c.assign_value("particles.count", int64_t{7400}, "dilatant_bench");
    c.assign("box.hi=[" + std::to_string(box_length) + "," + std::to_string(box_length) + "," +
                 std::to_string(box_insert_height) + "]",
             "dilatant_bench");
    c.assign("box.gravity=[0,0,-" + std::to_string(box_gravity) + "]", "dilatant_bench");
  }
  return c;
}

std::string dump_path(const std::string& name) { return workload_cache_dir() + "/" + name + ".dump"; }
std::string state_path(const std::string& name) { return workload_cache_dir() + "/" + name + ".state"; }
std::string box_dump_path(const std::string& origin) {
  return workload_cache_dir() + "/box_planar_7400_" + origin + ".dump";
}

int dump_type(const Domain& d, const ParticleInit& p) {
  if (p.group == Group::free) return 1;
  return p.position.z < 0.5 * (d.lo.z + d.hi.z) ? 2 : 3;
}

// The simulation's particles, wrapped into the domain, typed as above.
DumpFrame frame_of(const Simulation& sim) {
  return dump_frame(sim, sim.step(), [&](const ParticleInit& p) { return dump_type(sim.domain(), p); });
}

std::vector<ParticleInit> particles_of(const DumpFrame& f) {
  std::vector<ParticleInit> out;
  out.reserve(f.particles.size());
  for (const DumpParticle& d : f.particles) {
    ParticleInit p = d.particle;
    p.mass = d.mass;
    p.material = 0;
    p.group = d.type == 1 ? Group::free : Group::kinematic;
    out.push_back(p);
  }
  std::sort(out.begin(), out.end(), [](const ParticleInit& a, const ParticleInit& b) { return a.id < b.id; });
  return out;
}

std::unique_ptr<Simulation> simulation_of(const Workload& w, const Vec3d& gravity, int threads) {
  SimulationSettings s = w.run.settings;
  s.gravity = gravity;
  s.threads = threads;
  std::vector<Material> materials(std::max<std::size_t>(1, w.setup.material_count), w.run.material);
  auto sim = std::make_unique<Simulation>(w.setup.domain, materials, s);
  for (const Wall& wall : w.setup.walls) sim->add_wall(wall);
  for (const ParticleInit& p : w.setup.particles) sim->add_particle(p);
  return sim;
}

// Runs `steps` steps printing progress (rate, ETA) every ~10 % on stderr.
void run_with_progress(Workload& w, Simulation& sim, int64_t steps, const char* what) {
  using clock = std::chrono::steady_clock;
  const auto t0 = clock::now();
  const int64_t chunk = std::max<int64_t>(1, steps / 10);
  for (int64_t done = 0; done < steps;) {
    const int64_t k = std::min(chunk, steps - done);
    advance(w, sim, k);
    done += k;
    const double s = std::chrono::duration<double>(clock::now() - t0).count();
    std::fprintf(stderr, "dilatant bench: %s: %s: %lld / %lld steps, %.3g particle-steps/s, %.0f s left\n",
                 w.name.c_str(), what, static_cast<long long>(done), static_cast<long long>(steps),
                 static_cast<double>(done) * static_cast<double>(sim.particles().size()) / s,
                 s / static_cast<double>(done) * static_cast<double>(steps - done));
  }
}

// ---- box_planar ----------------------------------------------------------------

// The benchmark's set-up from a settled bed: periodic x, y; a fixed plane at z = 0 and a
// plane touching the top of the highest sphere (the domain's top), sliding at 1 m/s in x.
void box_setup_from(Workload& w, const DumpFrame& settled) {
  w.setup = ScenarioSetup{};
  w.setup.particles = particles_of(settled);
  for (ParticleInit& p : w.setup.particles) p.group = Group::free;  // every sphere of the bed is free
  double lid = -1e308;
  for (const ParticleInit& p : w.setup.particles) lid = std::max(lid, p.position.z + p.radius);
  w.setup.domain = settled.domain;
  w.setup.domain.periodic = {true, true, false};
  w.setup.domain.hi.z = lid;
  w.setup.gravity = {0, 0, -box_gravity};
  w.setup.walls.push_back(Wall::plane({0, 0, w.setup.domain.lo.z}, {0, 0, 1}));
  Wall top = Wall::plane({0, 0, lid}, {0, 0, 1});
  top.velocity = {box_lid_velocity, 0, 0};
  w.setup.walls.push_back(top);
  w.state = RunState{};
}

ScenarioSetup box_insertion(Workload& w) { return w.scenario->build(w.config, w.run); }

void prepare_box(Workload& w, int threads) {
  for (const char* origin : {"liggghts", "dilatant"}) {
    const std::string path = box_dump_path(origin);
    if (!fs::exists(path)) continue;
    try {
      const DumpFrame f = read_dump(path);
      if (f.particles.size() != 7400) throw SimulationError(path + ": not 7400 particles");
      w.origin = origin;
      w.cache_path = path;
      box_setup_from(w, f);
      return;
    } catch (const Error& e) {
      std::fprintf(stderr, "dilatant bench: box_planar: cannot use %s (%s)\n", path.c_str(), e.what());
    }
  }
  const std::string path = box_dump_path("dilatant");
  std::fprintf(stderr,
               "dilatant bench: box_planar: settling 7400 spheres with dilatant (%lld steps under %g m/s^2, %lld "
               "under %g; once, cached in %s; bench/liggghts/settle_box.sh makes the LIGGGHTS-settled one)...\n",
               static_cast<long long>(box_settle_fast_steps), box_fast_gravity,
               static_cast<long long>(box_settle_slow_steps), box_gravity, path.c_str());
  w.setup = box_insertion(w);
  auto sim = simulation_of(w, {0, 0, -box_fast_gravity}, threads);
  sim->setup();
  run_with_progress(w, *sim, box_settle_fast_steps, "settling fast");
  w.setup.particles = particles_of(frame_of(*sim));
  sim = simulation_of(w, {0, 0, -box_gravity}, threads);
  sim->setup();
  run_with_progress(w, *sim, box_settle_slow_steps, "settling under 9.81 m/s^2");
  DumpFrame f = frame_of(*sim);
  fs::create_directories(workload_cache_dir());
  write_dump(path, f);
  std::fprintf(stderr, "dilatant bench: box_planar: wrote %s (kinetic energy %.3g J)\n", path.c_str(),
               sim->kinetic_energy());
  w.origin = "dilatant";
  w.cache_path = path;
  box_setup_from(w, read_dump(path));
}

// ---- scenarios -------------------------------------------------------------------

bool read_cache(Workload& w, const Recipe& r) {
  const std::string dump = dump_path(w.name), state = state_path(w.name);
  if (!fs::exists(dump) || !fs::exists(state)) return false;
  try {
    RunState st = RunState::load(state);
    if (!st.has("bench.cache_version") || st.get_int("bench.cache_version") != cache_version) {
      std::fprintf(stderr, "dilatant bench: %s: %s is of another version: preparing again\n", w.name.c_str(),
                   state.c_str());
      return false;
    }
    const DumpFrame f = read_dump(dump);
    if (f.particles.size() != r.count) throw SimulationError(dump + ": wrong particle count");
    w.setup = ScenarioSetup{};
    w.setup.domain = st.domain();
    w.setup.gravity = st.gravity();
    w.setup.walls = st.walls();
    w.setup.material_count = static_cast<std::size_t>(st.get_int("setup.material_count"));
    w.setup.particles = particles_of(f);
    w.state = st;
    w.origin = "dilatant";
    w.cache_path = dump;
    return true;
  } catch (const Error& e) {
    std::fprintf(stderr, "dilatant bench: %s: cannot use the cache (%s): preparing again\n", w.name.c_str(),
                 e.what());
    return false;
  }
}

void prepare_scenario(Workload& w, const Recipe& r, int threads) {
  std::fprintf(stderr, "dilatant bench: %s: preparing the steady state (once; cached in %s): %s\n",
               w.name.c_str(), workload_cache_dir().c_str(), r.estimate);
  std::fprintf(stderr, "dilatant bench: %s: building the scenario's initial state (insertion, settling%s)...\n",
               w.name.c_str(), w.name == "chute" ? ", the chute's preparation" : "");
  // The executables' progress report (a line every 10 s into a log): the hopper's
  // fill takes minutes.
  PreparationProgress progress(::isatty(STDERR_FILENO) ? PreparationProgress::Mode::terminal
                                                       : PreparationProgress::Mode::log,
                               w.name);
  w.scenario->set_preparation_report([&progress](const SettleStatus& st) { progress(st); });
  w.setup = w.scenario->build(w.config, w.run);
  w.scenario->set_preparation_report({});
  progress.finish("initial state built");
  auto sim = simulation_of(w, w.setup.gravity, threads);
  sim->setup();
  w.scenario->start(*sim, w.config);
  const auto warm_steps = static_cast<int64_t>(std::llround(r.warm_up / w.run.settings.timestep));
  run_with_progress(w, *sim, warm_steps, "warm-up");

  RunState st;
  st.set_int("bench.cache_version", cache_version);
  st.set_domain(w.setup.domain, w.setup.gravity);
  st.set_walls(w.setup.walls);
  st.set_int("setup.material_count", static_cast<int64_t>(w.setup.material_count));
  st.set_int("bench.prepared_steps", sim->step());
  w.scenario->save_state(st);
  fs::create_directories(workload_cache_dir());
  write_dump(dump_path(w.name), frame_of(*sim));
  st.save(state_path(w.name));
  std::fprintf(stderr, "dilatant bench: %s: wrote %s and %s\n", w.name.c_str(), dump_path(w.name).c_str(),
               state_path(w.name).c_str());
  if (!read_cache(w, r)) throw SimulationError(w.name + ": cannot read back the state just cached");
}

// Atoms of a data file: ids + 1, diameter 2r, the material's density.
void write_data(const std::string& path, const std::string& title, const Domain& d,
                const std::vector<ParticleInit>& particles, const std::vector<int>& types, double density) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) throw SimulationError(path + ": cannot open for writing");
  int ntypes = 1;
  for (int t : types) ntypes = std::max(ntypes, t);
  std::fprintf(f, "LIGGGHTS data file: %s\n\n%zu atoms\n%d atom types\n\n", title.c_str(), particles.size(), ntypes);
  const char* axis[3] = {"x", "y", "z"};
  for (int a = 0; a < 3; ++a) std::fprintf(f, "%.17g %.17g %slo %shi\n", d.lo_of(a), d.hi_of(a), axis[a], axis[a]);
  std::fprintf(f, "\nAtoms\n\n");
  for (std::size_t k = 0; k < particles.size(); ++k) {
    const ParticleInit& p = particles[k];
    std::fprintf(f, "%lld %d %.17g %.17g %.17g %.17g %.17g\n", static_cast<long long>(p.id + 1), types[k],
                 2 * p.radius, density, d.wrap(0, p.position.x), d.wrap(1, p.position.y), d.wrap(2, p.position.z));
  }
  std::fprintf(f, "\nVelocities\n\n");
  for (const ParticleInit& p : particles)
    std::fprintf(f, "%lld %.17g %.17g %.17g %.17g %.17g %.17g\n", static_cast<long long>(p.id + 1), p.velocity.x,
                 p.velocity.y, p.velocity.z, p.angular_velocity.x, p.angular_velocity.y, p.angular_velocity.z);
  if (std::fclose(f) != 0) throw SimulationError(path + ": write failed");
}

}  // namespace

const std::vector<std::string>& workload_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const Recipe& r : recipes) n.push_back(r.name);
    return n;
  }();
  return names;
}

std::string workload_cache_dir() {
  if (const char* env = std::getenv("DILATANT_BENCH_CACHE_DIR"); env && *env) return env;
  return DILATANT_BENCH_CACHE_DIR;
}

Workload load_or_prepare(const std::string& name, int threads) {
  const Recipe& r = recipe(name);
  Workload w;
  w.name = name;
  w.scenario = make_scenario(name);
  w.config = make_config(name, *w.scenario, threads);
  w.run = derive_run_parameters(w.config);
  w.scenario->check(w.config, w.run);
  w.steps_per_iteration = r.steps_per_iteration;
  if (name == "box_planar")
    prepare_box(w, threads);
  else if (!read_cache(w, r))
    prepare_scenario(w, r, threads);
  return w;
}

std::unique_ptr<Simulation> make_workload_simulation(Workload& w, int threads) {
  auto sim = simulation_of(w, w.setup.gravity, threads);
  sim->setup();
  w.scenario->start(*sim, w.config);
  if (w.state.has("bench.cache_version")) w.scenario->load_state(w.state);
  return sim;
}

void advance(Workload& w, Simulation& sim, int64_t steps) { run_steps(*w.scenario, sim, steps); }

void export_workload(const Workload& w, const std::string& data_path, const std::string& stl_path) {
  std::vector<int> types;
  for (const ParticleInit& p : w.setup.particles) types.push_back(dump_type(w.setup.domain, p));
  write_data(data_path, "dilatant bench workload " + w.name + " (" + w.origin + " state, " + w.cache_path + ")",
             w.setup.domain, w.setup.particles, types, w.run.material.density);
  if (stl_path.empty()) return;
  std::FILE* f = std::fopen(stl_path.c_str(), "w");
  if (!f) throw SimulationError(stl_path + ": cannot open for writing");
  std::fprintf(f, "solid %s\n", w.name.c_str());
  auto facet = [&](const Vec3d& a, const Vec3d& b, const Vec3d& c) {
    const Vec3d n = cross(b - a, c - a);
    const double l = std::sqrt(dot(n, n));
    std::fprintf(f, "facet normal %.17g %.17g %.17g\nouter loop\n", n.x / l, n.y / l, n.z / l);
    for (const Vec3d& v : {a, b, c}) std::fprintf(f, "vertex %.17g %.17g %.17g\n", v.x, v.y, v.z);
    std::fprintf(f, "endloop\nendfacet\n");
  };
  for (const Wall& wall : w.setup.walls) {
    const Vec3d o = wall.origin, a = o + wall.edge_a, b = o + wall.edge_b;
    if (wall.shape == Wall::Shape::rectangle) {
      // Cut into strips about as long as they are wide: LIGGGHTS 3.8's mesh set-up
      // (SurfaceMesh edge activity, RegionNeighborList) stops on "assertion failed" for
      // triangles much larger than a periodic box length (the hopper's 8 mm depth);
      // coplanar strips are the same flat wall.
      const double la = std::sqrt(dot(wall.edge_a, wall.edge_a)), lb = std::sqrt(dot(wall.edge_b, wall.edge_b));
      const bool along_a = la >= lb;
      const int n = std::max(1, static_cast<int>(std::lround(along_a ? la / lb : lb / la)));
      const Vec3d step = (1.0 / n) * (along_a ? wall.edge_a : wall.edge_b), side = along_a ? wall.edge_b : wall.edge_a;
      for (int k = 0; k < n; ++k) {
        const Vec3d p0 = o + static_cast<double>(k) * step;
        const Vec3d p1 = k + 1 == n ? o + (along_a ? wall.edge_a : wall.edge_b) : o + static_cast<double>(k + 1) * step;
        facet(p0, p1, p1 + side);
        facet(p0, p1 + side, p0 + side);
      }
    } else if (wall.shape == Wall::Shape::triangle) {
      facet(o, a, b);
    } else {
      std::fclose(f);
      throw SimulationError(w.name + ": an infinite plane has no STL mesh (use a LIGGGHTS primitive wall)");
    }
  }
  std::fprintf(f, "endsolid %s\n", w.name.c_str());
  if (std::fclose(f) != 0) throw SimulationError(stl_path + ": write failed");
}

void export_box_insertion(const std::string& data_path) {
  Workload w;
  w.name = "box_planar";
  w.scenario = make_scenario(w.name);
  w.config = make_config(w.name, *w.scenario, 1);
  w.run = derive_run_parameters(w.config);
  w.scenario->check(w.config, w.run);
  w.setup = box_insertion(w);
  const std::vector<int> types(w.setup.particles.size(), 1);
  write_data(data_path, "box_planar insertion: 7400 spheres at rest, periodic x y, planes z = 0 and 0.1 m",
             w.setup.domain, w.setup.particles, types, w.run.material.density);
}

}  // namespace dilatant::bench

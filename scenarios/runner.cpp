#include "dilatant/scenarios/runner.hpp"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <memory>
#include <new>
#include <optional>
#include <stdexcept>
#include <string>
#include <system_error>
#include <type_traits>
#include <unistd.h>
#include <utility>
#include <vector>

#include "dilatant/common/error.hpp"
#include "dilatant/common/vec3.hpp"
#include "dilatant/config/config.hpp"
#include "dilatant/engine/domain.hpp"
#include "dilatant/engine/particle_store.hpp"
#include "dilatant/engine/simulation.hpp"
#include "dilatant/engine/wall.hpp"
#include "dilatant/io/frame_writer.hpp"
#include "dilatant/io/run_metadata.hpp"
#include "dilatant/kernels/material.hpp"
#include "dilatant/kernels/simd.hpp"
#include "dilatant/scenarios/bed_file.hpp"
#include "dilatant/scenarios/frame_capture.hpp"
#include "dilatant/scenarios/packing.hpp"
#include "dilatant/scenarios/progress.hpp"
#include "dilatant/scenarios/run_parameters.hpp"
#include "dilatant/scenarios/run_state.hpp"
#include "dilatant/scenarios/series_file.hpp"
#include "dilatant/scenarios/stop_request.hpp"
#include "dilatant/version.hpp"

namespace dilatant {

namespace fs = std::filesystem;

namespace {

extern "C" void request_stop(int sig) {
  record_stop_signal(sig);
  std::signal(sig, SIG_DFL);  // a second signal ends the process at once
}

// As box.import_free_type allows: one material per type.
constexpr int64_t max_materials = 1000;

struct Options {
  std::string config_file, out, bed;
  std::vector<std::string> sets;
  std::optional<int64_t> threads, seed, steps;
  std::optional<double> duration, frame_every;
  bool quiet = false, resume = false, overwrite = false, print_config = false, no_bed_cache = false;
};

struct Paths {
  explicit Paths(std::string directory) : dir(std::move(directory)) {}
  std::string file(const std::string& name) const { return (fs::path(dir) / name).string(); }
  std::string frames() const { return file("frames.h5"); }
  std::string config() const { return file("config.toml"); }
  std::string series() const { return file("series.csv"); }
  std::string bed() const { return file("bed.bin"); }
  std::string latest() const { return file("checkpoint.latest"); }
  std::string engine(int64_t step) const { return file("checkpoint-" + std::to_string(step) + ".engine"); }
  std::string state(int64_t step) const { return file("checkpoint-" + std::to_string(step) + ".state"); }
  std::string dir;
};

void write_text_atomically(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << text;
    if (!out.flush()) throw SimulationError(tmp + ": cannot write");
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) throw SimulationError(path + ": cannot rename into place");
}

int64_t latest_checkpoint_step(const Paths& paths) {
  std::ifstream in(paths.latest());
  long long step = -1;
  if (!in || !(in >> step) || step < 0)
    throw ConfigError(paths.latest() + ": no checkpoint to resume from (missing or corrupt)");
  return step;
}

// Defaults, then the file (or, resuming, the stored resolved config), then --set,
// then the dedicated flags.
void resolve_config(Config& config, const Options& o, const Paths& paths) {
  if (o.resume) {
    if (!fs::exists(paths.config())) throw ConfigError(paths.dir + ": nothing to resume (no config.toml there)");
    if (!o.config_file.empty())
      throw ConfigError("--resume continues " + paths.config() + "; do not pass --config with it");
    config.load_file(paths.config());
  } else if (!o.config_file.empty()) {
    config.load_file(o.config_file);
  }
  for (const std::string& s : o.sets) {
    if (o.resume && s.rfind("run.", 0) != 0)
      throw ConfigError("--set " + s + ": a resumed run keeps its physics; only run.* keys may change");
    config.assign(s, "--set");
  }
  if (o.threads) config.assign_value("run.threads", *o.threads, "--threads");
  if (o.seed) {
    if (o.resume) throw ConfigError("--seed: a resumed run keeps its packing; do not pass --seed with --resume");
    config.assign_value("run.seed", *o.seed, "--seed");
  }
  // --steps 0 would be run.steps = 0, which means "from run.duration" (25 s of the
  // study by default): refused rather than run for hours.
  if (o.steps && *o.steps == 0)
    throw ConfigError("--steps 0: give at least 1 step (run.steps = 0 in a config means: run for run.duration; "
                      "--duration sets the simulated time)");
  if (o.steps) config.assign_value("run.steps", *o.steps, "--steps");
  if (o.duration) {
    config.assign_value("run.duration", *o.duration, "--duration");
    config.assign_value("run.steps", int64_t{0}, "--duration");
  }
  if (o.frame_every) config.assign_value("run.frame_every", *o.frame_every, "--frame-every");
}

// Refuses to touch an earlier run unless asked (--overwrite or --resume).
void check_output_dir(const Options& o, const Paths& paths) {
  if (o.resume) {
    // Without its frame file a checkpoint still continues (into a new frames.h5): a run
    // continued on another machine from its stored checkpoint (reproduction/README.md).
    if (!fs::exists(paths.frames()) && !fs::exists(paths.latest()))
      throw ConfigError(paths.frames() + ": nothing to resume (no frame file, no checkpoint)");
    return;
  }
  if (fs::exists(paths.frames()) && !o.overwrite)
    throw ConfigError(paths.frames() +
                      ": exists; refusing to overwrite an earlier run (use --overwrite to replace it, "
                      "or --resume to continue it)");
}

// --overwrite: the earlier run's outputs, removed only once the new run's initial
// state is built and set up, so that an input that fails (a bad import, a blow-up at
// set-up) loses nothing.
void remove_earlier_outputs(const Paths& paths) {
  for (const auto& entry : fs::directory_iterator(paths.dir)) {
    const std::string name = entry.path().filename().string();
    const bool ours = name == "frames.h5" || name == "frames.xmf" || name == "series.csv" ||
                      name == "config.toml" || name == "bed.bin" || name.rfind("checkpoint", 0) == 0;
    if (ours) fs::remove(entry.path());
  }
}

class Run {
 public:
  Run(Scenario& scenario, const Config& config, const RunParameters& params, const Paths& paths, const Options& o)
      : scenario_(scenario), config_(config), params_(params), paths_(paths), options_(o) {}

  int execute();

 private:
  std::unique_ptr<Simulation> make_simulation(const ScenarioSetup& setup) const;
  void check_unchanged_physics(const RunState& state) const;
  ScenarioSetup build_initial_state();
  void write_frame();
  void write_series_row();
  void checkpoint();
  void advance(int64_t steps);

  Scenario& scenario_;
  const Config& config_;
  const RunParameters& params_;
  const Paths& paths_;
  const Options& options_;
  ScenarioSetup setup_;
  std::unique_ptr<Simulation> sim_;
  std::unique_ptr<io::FrameWriter> frames_;
  std::unique_ptr<SeriesFile> series_;
  int64_t frames_written_ = 0;
  int64_t last_checkpoint_ = -1;
  // The prepared bed, saved into the output directory once the earlier outputs are gone.
  std::optional<Bed> bed_;
  std::string bed_keys_;
};

// A new run's initial state: from --bed FILE, the cache, or a fresh preparation
// (which is then cached). Messages go to stderr unless --quiet.
ScenarioSetup Run::build_initial_state() {
  const std::vector<std::string> keys = scenario_.bed_keys(config_);
  const std::string name = scenario_.name();
  if (keys.empty()) {
    if (!options_.bed.empty())
      throw ConfigError("--bed " + options_.bed + ": this " + name + " run prepares no bed (it imports its state)");
    return scenario_.build(config_, params_);
  }
  bed_keys_ = bed_keys_text(config_, keys);
  auto say = [&](const std::string& text) {
    if (!options_.quiet) std::fprintf(stderr, "%s: %s\n", name.c_str(), text.c_str());
  };
  if (!options_.bed.empty()) {
    BedFile f = read_bed(options_.bed);
    const std::string differ = bed_mismatch(f, name, bed_keys_);
    if (!differ.empty())
      throw ConfigError("--bed " + options_.bed + ": prepared with other keys than this run's (" + differ +
                        "); a bed is reusable only with the same preparation keys (docs/scenarios.md \"Preparation and beds\")");
    say("bed from " + options_.bed);
    bed_ = std::move(f.bed);
    return scenario_.from_bed(*bed_, config_, params_);
  }
  const std::string cache_dir = options_.no_bed_cache ? "" : bed_cache_dir();
  const std::string cached = cache_dir.empty() ? "" : bed_cache_path(cache_dir, name, bed_keys_);
  if (!cached.empty() && fs::exists(cached)) {
    try {
      BedFile f = read_bed(cached);
      if (bed_mismatch(f, name, bed_keys_).empty()) {
        say("bed from the cache, " + cached + " (--no-bed-cache prepares it anew)");
        bed_ = std::move(f.bed);
        return scenario_.from_bed(*bed_, config_, params_);
      }
      say("warning: " + cached + " holds another preparation (a hash collision?); preparing anew");
    } catch (const Error& e) {  // an unreadable or corrupt cache entry
      say(std::string("warning: ") + e.what() + "; preparing anew");
    }
  }
  const bool terminal = ::isatty(STDERR_FILENO) != 0;
  PreparationProgress progress(options_.quiet ? PreparationProgress::Mode::off
                               : terminal     ? PreparationProgress::Mode::terminal
                                              : PreparationProgress::Mode::log,
                               name);
  scenario_.set_preparation_report([&progress](const SettleStatus& st) { progress(st); });
  bed_ = scenario_.prepare(config_, params_);
  scenario_.set_preparation_report({});
  progress.finish("bed prepared");
  if (!cached.empty()) {
    try {
      fs::create_directories(fs::path(cached).parent_path());
      write_bed(cached, name, bed_keys_, *bed_);
      say("bed cached in " + cached);
    } catch (const std::exception& e) {
      say(std::string("warning: cannot cache the bed: ") + e.what());
    }
  }
  return scenario_.from_bed(*bed_, config_, params_);
}

std::unique_ptr<Simulation> Run::make_simulation(const ScenarioSetup& setup) const {
  SimulationSettings settings = params_.settings;
  settings.gravity = setup.gravity;
  std::vector<Material> materials(std::max<std::size_t>(1, setup.material_count), params_.material);
  auto sim = std::make_unique<Simulation>(setup.domain, materials, settings);
  for (const Wall& w : setup.walls) sim->add_wall(w);
  return sim;
}

// A resumed run keeps its physics: every key but run.* must have the value the
// checkpoint was written with (config.toml edited, or --set, in between).
void Run::check_unchanged_physics(const RunState& state) const {
  for (const auto& [stored_key, stored] : state.texts()) {
    if (stored_key.rfind("config.", 0) != 0) continue;
    const std::string name = stored_key.substr(7);
    if (!config_.has(name))
      throw ConfigError(paths_.config() + ": key '" + name + "' of the checkpointed run is unknown to this build");
    const std::string now = to_toml_value(config_.value(name));
    if (now != stored)
      throw ConfigError(config_.source_of(name) + ": key '" + name + "' = " + now + ", but the run was checkpointed with " +
                        stored + ": a resumed run keeps its physics, only run.* keys may change (restore the value, "
                        "or start a new run)");
  }
}

void Run::write_frame() {
  frames_->append(capture_frame(*sim_));
  ++frames_written_;
  series_->flush();
}

void Run::write_series_row() { series_->write(sim_->time(), sim_->step(), scenario_.series_row(*sim_)); }

void Run::checkpoint() {
  const int64_t step = sim_->step();
  if (step == last_checkpoint_) return;
  series_->flush();
  sim_->save_checkpoint(paths_.engine(step));
  RunState state;
  state.set_domain(setup_.domain, setup_.gravity);
  state.set_walls(setup_.walls);
  state.set_int("setup.material_count", static_cast<int64_t>(setup_.material_count));
  state.set_int("run.step", step);
  state.set_int("run.series_bytes", series_->bytes());
  state.set_int("run.frames", frames_written_);
  for (const auto& [name, key] : config_.keys())
    if (name.rfind("run.", 0) != 0) state.set_text("config." + name, to_toml_value(key.value));
  scenario_.save_state(state);
  state.save(paths_.state(step));
  // The pointer file is the commit point; the previous pair is removed only after it.
  write_text_atomically(paths_.latest(), std::to_string(step) + "\n");
  if (last_checkpoint_ >= 0) {
    std::remove(paths_.engine(last_checkpoint_).c_str());
    std::remove(paths_.state(last_checkpoint_).c_str());
  }
  last_checkpoint_ = step;
}

void Run::advance(int64_t steps) { run_steps(scenario_, *sim_, steps); }

int Run::execute() {
  io::RunMetadata meta;
  meta.dilatant_version = DILATANT_VERSION;
  meta.simd_arch = simd::arch_name();
  meta.threads = params_.settings.threads;
  meta.seed = static_cast<int64_t>(params_.seed);
  meta.scenario = scenario_.name();
  meta.config = config_.to_toml();

  if (options_.resume) {
    const int64_t step = latest_checkpoint_step(paths_);
    // A finished run asked for fewer steps than it has: refuse, rather than exit 0 as
    // if the shorter run had been made (docs/scenarios.md, "Command line").
    if (step > params_.end_step) {
      throw ConfigError("--resume: the run in " + paths_.dir + " is at step " + std::to_string(step) +
                        " already, past the requested end at step " + std::to_string(params_.end_step) + " (" +
                        config_.source_of("run.steps") + "): nothing to do; ask for more (--steps or --duration) " +
                        "to continue it");
    }
    if (step == params_.end_step && !options_.quiet)
      std::fprintf(stderr, "%s: the run in %s already reached step %lld: nothing to run\n", scenario_.name().c_str(),
                   paths_.dir.c_str(), static_cast<long long>(step));
    const RunState state = RunState::load(paths_.state(step));
    check_unchanged_physics(state);
    setup_.domain = state.domain();
    setup_.gravity = state.gravity();
    setup_.walls = state.walls();
    setup_.material_count = static_cast<std::size_t>(state.get_int("setup.material_count", 1, max_materials));
    sim_ = make_simulation(setup_);
    sim_->load_checkpoint(paths_.engine(step));
    if (sim_->step() != step)
      throw SimulationError(paths_.engine(step) + ": holds step " + std::to_string(sim_->step()) + ", its name says " +
                            std::to_string(step));
    last_checkpoint_ = step;
    frames_written_ = state.get_int("run.frames", 0, step + 1);
    const int64_t series_bytes = state.get_int("run.series_bytes", 0, std::numeric_limits<int64_t>::max());
    std::error_code size_error;
    const auto series_size = fs::file_size(paths_.series(), size_error);
    if (size_error || static_cast<uintmax_t>(series_bytes) > series_size)
      throw SimulationError(paths_.series() + ": " + (size_error ? "missing" : std::to_string(series_size) + " bytes") +
                            ", but the checkpoint at step " + std::to_string(step) + " stored " +
                            std::to_string(series_bytes) + ": the series is shorter than its checkpoint");
    io::WriterOptions wo;
    wo.mode = io::OpenMode::append;
    wo.keep_frames_up_to = step;
    // Used only when the frame file is gone and a new one starts (an existing one keeps its own).
    meta.domain = frame_domain(setup_.domain, setup_.gravity, params_.material.density, params_.mean_diameter);
    frames_ = std::make_unique<io::FrameWriter>(paths_.frames(), meta, wo);
    series_ = std::make_unique<SeriesFile>(paths_.series(), series_bytes);
    scenario_.start(*sim_, config_);
    scenario_.load_state(state);
  } else {
    setup_ = build_initial_state();
    sim_ = make_simulation(setup_);
    try {
      for (const ParticleInit& p : setup_.particles) sim_->add_particle(p);
      setup_.particles.clear();
      sim_->setup();
    } catch (const SimulationError& e) {
      const std::string source = scenario_.input_source(config_);
      if (source.empty()) throw;
      throw SimulationError(source + ": " + e.what());
    }
    // Created only now, so that a preparation that fails or is stopped leaves nothing.
    fs::create_directories(paths_.dir);
    if (options_.overwrite) remove_earlier_outputs(paths_);
    if (bed_) {
      write_bed(paths_.bed(), scenario_.name(), bed_keys_, *bed_);
      bed_.reset();
    }
    meta.domain = frame_domain(setup_.domain, setup_.gravity, params_.material.density, params_.mean_diameter);
    frames_ = std::make_unique<io::FrameWriter>(paths_.frames(), meta);
    scenario_.start(*sim_, config_);  // before the columns: they may depend on the started state (slabs)
    series_ = std::make_unique<SeriesFile>(paths_.series(), scenario_.series_columns());
    write_series_row();
    write_frame();
  }
  write_text_atomically(paths_.config(), config_.to_toml());
  // From here on a stop request ends the run at the next frame, with a checkpoint
  // (during the preparation it ends the process at once: there is nothing to keep).
  std::signal(SIGINT, request_stop);
  std::signal(SIGTERM, request_stop);

  const bool show = !options_.quiet && ::isatty(STDERR_FILENO);
  Progress progress(show, sim_->step(), params_.end_step, params_.settings.timestep, sim_->particles().size());
  auto next_multiple = [](int64_t step, int64_t every) { return (step / every + 1) * every; };
  // A stop request is acted on at the next series row, not at the next frame, which
  // may be hours away: a checkpoint there, from which --resume continues to the same
  // bytes. Rows, not any step: the scenarios' series state (wall stresses summed since
  // the last row, the hopper's positions at it) is kept only as of a row, and frames
  // fall on rows too (run_parameters.cpp).
  while (sim_->step() < params_.end_step) {
    const int64_t step = sim_->step();
    const int64_t target = std::min({next_multiple(step, params_.series_steps),
                                     next_multiple(step, params_.frame_steps), params_.end_step});
    advance(target - step);
    const bool row = sim_->step() % params_.series_steps == 0;
    if (row) write_series_row();
    if (sim_->step() % params_.frame_steps == 0) {
      write_frame();
      if (frames_written_ % params_.checkpoint_every == 0) checkpoint();
    }
    progress.update(sim_->step());
    if (row && stop_signal_number() != 0) break;
  }
  progress.finish(sim_->step());
  checkpoint();
  series_->flush();
  if (stop_signal_number() != 0) {
    std::fprintf(stderr, "%s: stopped by signal %d at step %lld; continue with --resume --out %s\n",
                 scenario_.name().c_str(), stop_signal_number(), static_cast<long long>(sim_->step()),
                 paths_.dir.c_str());
    return 128 + stop_signal_number();
  }
  scenario_.finish(*sim_, config_, paths_.dir);
  if (!options_.quiet)
    std::printf("%s: %lld steps, %lld frames in %s\n", scenario_.name().c_str(),
                static_cast<long long>(sim_->step()), static_cast<long long>(frames_written_), paths_.dir.c_str());
  return 0;
}

}  // namespace

int run_scenario_main(int argc, char** argv, Scenario& scenario) {
  const std::string program = "dilatant-" + [&] {
    std::string n = scenario.name();
    std::replace(n.begin(), n.end(), '_', '-');
    return n;
  }();
  CLI::App app{program + ": the " + scenario.name() + " geometry of the study (docs/scenarios.md)"};
  Options o;
  o.out = scenario.name() + "-run";
  app.add_option("--config", o.config_file, "TOML input (SI units; see --print-config for every key)");
  app.add_option("--set", o.sets, "override one key: --set section.key=value (repeatable)");
  app.add_option("--out", o.out, "output directory")->capture_default_str();
  app.add_option("--threads", o.threads, "worker threads (run.threads)");
  app.add_option("--seed", o.seed, "random seed (run.seed)");
  auto* duration = app.add_option("--duration", o.duration, "simulated time to run in total [s] (run.duration)");
  app.add_option("--steps", o.steps, "steps to run in total, at least 1 (run.steps)")->excludes(duration);
  app.add_option("--frame-every", o.frame_every, "simulated time between frames [s] (run.frame_every)");
  app.add_flag("--quiet", o.quiet, "no progress or summary output");
  auto* resume = app.add_flag("--resume", o.resume, "continue the run in --out from its last checkpoint");
  app.add_flag("--overwrite", o.overwrite, "replace an earlier run's outputs in --out")->excludes(resume);
  app.add_option("--bed", o.bed,
                 "start from this prepared bed (e.g. an earlier run's bed.bin; its preparation keys must match)")
      ->excludes(resume);
  app.add_flag("--no-bed-cache", o.no_bed_cache,
               "neither read nor write the bed cache ($DILATANT_CACHE_DIR or ~/.cache/dilatant)");
  app.add_flag("--print-config", o.print_config, "print the resolved configuration and exit");
  app.set_version_flag("--version", version_line(program));
  CLI11_PARSE(app, argc, argv);
  // Past the file size limit (ulimit -f) a write fails with EFBIG, which the writers
  // report, instead of the signal ending the process with files half written.
  std::signal(SIGXFSZ, SIG_IGN);

  try {
    const Paths paths(o.out);
    Config config;
    add_common_keys(config);
    scenario.add_keys(config);
    resolve_config(config, o, paths);
    const RunParameters params = derive_run_parameters(config);
    scenario.check(config, params);
    if (o.print_config) {
      std::fputs(config.to_toml().c_str(), stdout);
      return 0;
    }
    check_output_dir(o, paths);
    scenario.check_output(config, paths.dir);
    Run run(scenario, config, params, paths, o);
    return run.execute();
  } catch (const StopRequested& e) {
    std::fprintf(stderr, "%s: %s (signal %d)\n", program.c_str(), e.what(), stop_signal_number());
    return 128 + stop_signal_number();
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "%s: out of memory (the input asks for more than this machine has)\n", program.c_str());
  } catch (const std::exception& e) {
    // The project's errors and the file system's are the user's to fix; anything else is a bug.
    const char* what = e.what();
    const bool expected = dynamic_cast<const Error*>(&e) != nullptr || dynamic_cast<const fs::filesystem_error*>(&e) != nullptr;
    std::fprintf(stderr, "%s: %s%s\n", program.c_str(), expected ? "" : "internal error: ", what);
  }
  return 1;
}

}  // namespace dilatant

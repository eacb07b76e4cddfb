// profiles.csv and fits.json (profiles.h5 in profile_h5.cpp).
#include <Eigen/Core>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <nlohmann/json_fwd.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "dilatant/analysis/analysis_config.hpp"
#include "dilatant/analysis/fits.hpp"
#include "dilatant/analysis/pipeline.hpp"
#include "dilatant/analysis/profile.hpp"

namespace dilatant::analysis {

void write_profiles_h5(const AnalysisResult& result, const std::string& path);

namespace {

// A CSV number at full precision (round trip), empty when undefined.
std::string csv_number(double v) {
  if (!std::isfinite(v)) return "";
  char text[32];
  std::snprintf(text, sizeof(text), "%.17g", v);
  return text;
}

void write_csv(const AnalysisResult& result, const std::string& path) {
  std::ofstream out(path);
  const auto& columns = profile_columns();
  out << "series,source,position,x,y,z,frames";
  for (const ProfileColumn& c : columns) out << ',' << c.name << ',' << c.name << "_se";
  out << ",below_mu_s\n";
  for (const Profile& p : result.profiles) {
    for (std::size_t k = 0; k < p.positions(); ++k) {
      out << p.series << ',' << p.source << ',' << k;
      for (int a = 0; a < 3; ++a) out << ',' << csv_number(p.coordinate[k][a]);
      out << ',' << p.frames;
      for (std::size_t c = 0; c < columns.size(); ++c) {
        // Empty cells for undefined values (e.g. mu where P <= 0).
        const double m = p.mean[c][k], s = p.standard_error[c][k];
        out << ',' << csv_number(m) << ',' << csv_number(s);
      }
      out << ',' << p.below_mu_s[k] << '\n';
    }
  }
  if (!out) throw std::runtime_error(path + ": cannot write");
}

using Json = nlohmann::ordered_json;  // keeps the keys in the order written

// nlohmann writes NaN and infinities as null, as fits.json promises.
void add_estimate(Json& o, const std::string& name, const Estimate& e) {
  o[name] = e.value;
  o[name + "_se"] = e.standard_error;
  o[name + "_bootstrap_se"] = e.bootstrap_error;
  o[name + "_ci95"] = {e.ci_low, e.ci_high};
}

template <class Fit>
void add_status(Json& o, const Fit& fit) {
  o["status"] = name_of(fit.status);
  o["status_reason"] = fit.status_reason;
  o["points"] = fit.points;
  o["data_I_range"] = {fit.I_min, fit.I_max};
}

void write_json(const AnalysisResult& r, const AnalysisConfig& config, const std::string& path) {
  Json root;
  Json& phi = root["phi_I"];
  phi["model"] = "phi = phi_c - A*I";
  add_status(phi, r.phi_fit);
  add_estimate(phi, "phi_c", r.phi_fit.phi_c);
  add_estimate(phi, "A", r.phi_fit.A);
  phi["rms_residual"] = r.phi_fit.rms_residual;

  Json& mu = root["mu_I"];
  mu["model"] = "mu = mu_s + (mu_2 - mu_s)/(I_0/I + 1)";
  add_status(mu, r.mu_fit);
  add_estimate(mu, "mu_s", r.mu_fit.mu_s);
  add_estimate(mu, "mu_2", r.mu_fit.mu_2);
  add_estimate(mu, "I_0", r.mu_fit.I_0);
  mu["rms_residual"] = r.mu_fit.rms_residual;
  mu["iterations"] = r.mu_fit.iterations;

  root["classification"] = {{"source", r.reference.source},   {"ref_phi_c", r.reference.phi_c},
                            {"ref_A", r.reference.A},         {"ref_mu_s", r.reference.mu_s},
                            {"ref_mu_2", r.reference.mu_2},   {"ref_I_0", r.reference.I_0}};
  root["fit_settings"] = {{"I_min", config.fit_I_min},
                          {"I_max", config.fit_I_max},
                          {"bootstrap_replicates", config.bootstrap.replicates},
                          {"bootstrap_seed", config.bootstrap.seed}};
  Json& series = root["series"] = Json::array();
  for (const Profile& p : r.profiles) {
    series.push_back({{"name", p.series},
                      {"source", p.source},
                      {"scenario", p.scenario},
                      {"layout", p.layout},
                      {"cutoff", p.cutoff},
                      {"frames", p.frames},
                      {"first_step", p.first_step},
                      {"last_step", p.last_step},
                      {"points_per_position", p.points_per_position}});
  }
  std::ofstream file(path);
  // Invalid UTF-8 in a name (a file path) is replaced, not an exception after the run.
  file << root.dump(2, ' ', false, Json::error_handler_t::replace) << "\n";
  if (!file) throw std::runtime_error(path + ": cannot write");
}

}  // namespace

void write_outputs(const AnalysisResult& result, const AnalysisConfig& config) {
  namespace fs = std::filesystem;
  fs::create_directories(config.out_dir);
  const std::string csv = (fs::path(config.out_dir) / "profiles.csv").string();
  const std::string h5 = (fs::path(config.out_dir) / "profiles.h5").string();
  const std::string json = (fs::path(config.out_dir) / "fits.json").string();
  if (!config.overwrite) {
    for (const std::string& f : {csv, h5, json}) {
      if (fs::exists(f)) throw std::runtime_error(f + ": exists; use --overwrite to replace it");
    }
  }
  write_csv(result, csv);
  write_profiles_h5(result, h5);
  write_json(result, config, json);
}

}  // namespace dilatant::analysis

// profiles.csv and fits.json (profiles.h5 in profile_h5.cpp).
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "dilatant/analysis/pipeline.hpp"
#include "json_writer.hpp"

namespace dilatant::analysis {

void write_profiles_h5(const AnalysisResult& result, const std::string& path);

namespace {

using detail::json_number;

void write_csv(const AnalysisResult& result, const std::string& path) {
  std::ofstream out(path);
  const auto& columns = profile_columns();
  out << "series,source,position,x,y,z,frames";
  for (const ProfileColumn& c : columns) out << ',' << c.name << ',' << c.name << "_se";
  out << ",below_mu_s\n";
  for (const Profile& p : result.profiles) {
    for (std::size_t k = 0; k < p.positions(); ++k) {
      out << p.series << ',' << p.source << ',' << k;
      for (int a = 0; a < 3; ++a) out << ',' << json_number(p.coordinate[k][a]);
      out << ',' << p.frames;
      for (std::size_t c = 0; c < columns.size(); ++c) {
        // Empty cells for undefined values (e.g. mu where P <= 0).
        const double m = p.mean[c][k], s = p.standard_error[c][k];
        out << ',' << (std::isfinite(m) ? json_number(m) : "") << ',' << (std::isfinite(s) ? json_number(s) : "");
      }
      out << ',' << p.below_mu_s[k] << '\n';
    }
  }
  if (!out) throw std::runtime_error(path + ": cannot write");
}

void add_estimate(detail::JsonObject& o, const std::string& name, const Estimate& e) {
  o.number(name, e.value);
  o.number(name + "_se", e.standard_error);
  o.number(name + "_bootstrap_se", e.bootstrap_error);
  o.raw(name + "_ci95", "[" + json_number(e.ci_low) + ", " + json_number(e.ci_high) + "]");
}

void write_json(const AnalysisResult& r, const AnalysisConfig& config, const std::string& path) {
  std::ostringstream out;
  detail::JsonObject root(out);
  {
    std::ostringstream s;
    detail::JsonObject o(s, root.child_indent());
    o.text("model", "phi = phi_c - A*I");
    o.boolean("ok", r.phi_fit.ok);
    o.number("points", static_cast<double>(r.phi_fit.points));
    add_estimate(o, "phi_c", r.phi_fit.phi_c);
    add_estimate(o, "A", r.phi_fit.A);
    o.number("rms_residual", r.phi_fit.rms_residual);
    o.close();
    root.raw("phi_I", s.str());
  }
  {
    std::ostringstream s;
    detail::JsonObject o(s, root.child_indent());
    o.text("model", "mu = mu_s + (mu_2 - mu_s)/(I_0/I + 1)");
    o.boolean("ok", r.mu_fit.ok);
    o.number("points", static_cast<double>(r.mu_fit.points));
    add_estimate(o, "mu_s", r.mu_fit.mu_s);
    add_estimate(o, "mu_2", r.mu_fit.mu_2);
    add_estimate(o, "I_0", r.mu_fit.I_0);
    o.number("rms_residual", r.mu_fit.rms_residual);
    o.number("iterations", r.mu_fit.iterations);
    o.close();
    root.raw("mu_I", s.str());
  }
  {
    std::ostringstream s;
    detail::JsonObject o(s, root.child_indent());
    o.text("source", r.reference.source);
    o.number("ref_phi_c", r.reference.phi_c);
    o.number("ref_A", r.reference.A);
    o.number("ref_mu_s", r.reference.mu_s);
    o.number("ref_mu_2", r.reference.mu_2);
    o.number("ref_I_0", r.reference.I_0);
    o.close();
    root.raw("classification", s.str());
  }
  {
    std::ostringstream s;
    detail::JsonObject o(s, root.child_indent());
    o.number("I_min", config.fit_I_min);
    o.number("I_max", config.fit_I_max);
    o.number("bootstrap_replicates", static_cast<double>(config.bootstrap.replicates));
    o.number("bootstrap_seed", static_cast<double>(config.bootstrap.seed));
    o.close();
    root.raw("fit_settings", s.str());
  }
  std::string series = "[";
  for (std::size_t k = 0; k < r.profiles.size(); ++k) {
    const Profile& p = r.profiles[k];
    std::ostringstream s;
    detail::JsonObject o(s, root.child_indent() + 2);
    o.text("name", p.series);
    o.text("source", p.source);
    o.text("scenario", p.scenario);
    o.text("layout", p.layout);
    o.number("cutoff", p.cutoff);
    o.number("frames", static_cast<double>(p.frames));
    o.number("first_step", static_cast<double>(p.first_step));
    o.number("last_step", static_cast<double>(p.last_step));
    o.number("points_per_position", static_cast<double>(p.points_per_position));
    o.close();
    series += (k == 0 ? "\n" : ",\n") + std::string(static_cast<std::size_t>(root.child_indent() + 2), ' ') + s.str();
  }
  series += "\n" + std::string(static_cast<std::size_t>(root.child_indent()), ' ') + "]";
  root.raw("series", series);
  root.close();
  std::ofstream file(path);
  file << out.str() << "\n";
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

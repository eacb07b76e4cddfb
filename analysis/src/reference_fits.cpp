// Reads back the constants of a fits.json written by write_outputs. Only our own files
// need to be understood, so a key search is enough: each key occurs once.
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "dilatant/analysis/pipeline.hpp"

namespace dilatant::analysis {

namespace {

double number_after(const std::string& text, const std::string& key, const std::string& path) {
  const std::string quoted = "\"" + key + "\":";
  const std::size_t at = text.find(quoted);
  if (at == std::string::npos) throw std::runtime_error(path + ": no \"" + key + "\" in reference fits");
  try {
    return std::stod(text.substr(at + quoted.size()));
  } catch (const std::exception&) {
    throw std::runtime_error(path + ": \"" + key + "\" is not a number");
  }
}

}  // namespace

ReferenceConstants read_reference_fits(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot read reference fits");
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  ReferenceConstants r;
  r.source = path;
  r.phi_c = number_after(text, "phi_c", path);
  r.A = number_after(text, "A", path);
  r.mu_s = number_after(text, "mu_s", path);
  r.mu_2 = number_after(text, "mu_2", path);
  r.I_0 = number_after(text, "I_0", path);
  return r;
}

int run_plot_script(const AnalysisConfig& config) {
  const std::string command = "'" + config.python + "' '" + config.plot_script + "' '" + config.out_dir + "'";
  return std::system(command.c_str());
}

}  // namespace dilatant::analysis

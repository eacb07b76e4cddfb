// Reads the constants to classify and compare against (--reference-fits) from JSON:
// a fits.json of dilatant-analyze (phi_I.phi_c, mu_I.mu_s, ...), the campaign's
// docs/reproduction/constants.json ({"phi_c": {"value": ..}, ...}) or a flat
// {"phi_c": 0.59, ...}.
#include <cstdlib>
#include <fstream>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <nlohmann/json_fwd.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "dilatant/analysis/analysis_config.hpp"
#include "dilatant/analysis/pipeline.hpp"

namespace dilatant::analysis {

namespace {

using Json = nlohmann::json;

// The value of `key`, looked up as fit.key, key and key.value in that order.
double constant(const Json& root, const char* fit, const char* key, const std::string& path) {
  const std::string tried = std::string(fit) + "." + key + ", " + key + " or " + key + ".value";
  const Json* found = nullptr;
  std::string where;
  if (root.contains(fit) && root[fit].is_object() && root[fit].contains(key)) {
    found = &root[fit][key];
    where = std::string(fit) + "." + key;
  } else if (root.contains(key)) {
    found = &root[key];
    where = key;
    if (found->is_object()) {
      if (!found->contains("value"))
        throw std::runtime_error(path + ": \"" + where + "\" is an object without a \"value\" (looked for " +
                                 tried + ")");
      found = &(*found)["value"];
      where += ".value";
    }
  }
  if (!found) throw std::runtime_error(path + ": no \"" + std::string(key) + "\" in the reference fits (looked for " +
                                       tried + ")");
  if (found->is_null())
    throw std::runtime_error(path + ": \"" + where + "\" is null (that fit failed); give reference fits with a value");
  if (!found->is_number())
    throw std::runtime_error(path + ": \"" + where + "\" is " + found->type_name() + " " + found->dump() +
                             ", expected a number");
  return found->get<double>();
}

}  // namespace

ReferenceConstants read_reference_fits(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot read reference fits");
  Json root;
  try {
    root = Json::parse(in);
  } catch (const Json::parse_error& e) {
    throw std::runtime_error(path + ": not valid JSON: " + e.what());
  }
  if (!root.is_object()) throw std::runtime_error(path + ": reference fits must be a JSON object, not " +
                                                  std::string(root.type_name()));
  ReferenceConstants r;
  r.source = path;
  r.phi_c = constant(root, "phi_I", "phi_c", path);
  r.A = constant(root, "phi_I", "A", path);
  r.mu_s = constant(root, "mu_I", "mu_s", path);
  r.mu_2 = constant(root, "mu_I", "mu_2", path);
  r.I_0 = constant(root, "mu_I", "I_0", path);
  return r;
}

int run_plot_script(const AnalysisConfig& config) {
  const std::string command = "'" + config.python + "' '" + config.plot_script + "' '" + config.out_dir + "'";
  return std::system(command.c_str());
}

}  // namespace dilatant::analysis

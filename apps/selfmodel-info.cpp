// selfmodel-info: prints the version, git revision, library versions and data directory, and
// checks configuration files (syntax, duplicate keys, --set overrides) with provenance.
#include <iostream>

#include "app_common.hpp"
#include "selfmodel/core/npy.hpp"
#include "selfmodel/core/paths.hpp"
#include "selfmodel/core/version.hpp"

int main(int argc, char** argv) {
  using namespace selfmodel;
  app::App app("selfmodel-info",
               "Prints selfmodel's version, the libraries it was built with and where its data "
               "(configs/, robots/) is; with --check-config, parses a configuration file.",
               app::kSet | app::kVerbosity);
  std::string check_config;
  std::string inspect_npz;
  bool as_json = false;
  app.cli().add_option("--check-config", check_config,
                       "parse FILE (plus any --set) and print every key with its origin");
  app.cli().add_option("--inspect-npz", inspect_npz,
                       "list the arrays (dtype, shape) of an .npz or .npy file");
  app.cli().add_flag("--json", as_json, "print machine-readable JSON");

  return app::run_app(argc, argv, app, [&](app::App& a) {
    if (!inspect_npz.empty()) {
      std::map<std::string, NpyArray> arrays;
      if (std::filesystem::path(inspect_npz).extension() == ".npy")
        arrays.emplace(std::filesystem::path(inspect_npz).stem().string(), read_npy(inspect_npz));
      else
        arrays = read_npz(inspect_npz);
      for (const auto& [name, a] : arrays) {
        std::string shape;
        for (auto d : a.shape) shape += (shape.empty() ? "" : ", ") + std::to_string(d);
        std::cout << name << ": " << a.dtype << " (" << shape << ")\n";
      }
      return 0;
    }
    if (!check_config.empty()) {
      const Config c = Config::from_file_and_overrides(check_config, a.flags().sets);
      const auto entries = c.entries();
      if (as_json) {
        nlohmann::json j = nlohmann::json::array();
        for (const auto& e : entries)
          j.push_back({{"key", e.path}, {"value", e.value}, {"origin", e.origin.describe()}});
        std::cout << j.dump(2) << "\n";
      } else {
        std::cout << check_config << ": valid YAML, " << entries.size() << " keys\n";
        for (const auto& e : entries)
          std::cout << "  " << e.path << " = " << e.value << "    # " << e.origin.describe()
                    << "\n";
      }
      return 0;
    }
    std::string data, data_error;
    try {
      data = data_dir().string();
    } catch (const IoError& e) {
      data_error = e.what();  // informative, not fatal: info must work on a broken install
    }
    if (as_json) {
      nlohmann::json j;
      j["version"] = version();
      j["git_revision"] = git_revision();
      j["library_versions"] = library_versions();
      j["data_dir"] = data.empty() ? nlohmann::json(nullptr) : nlohmann::json(data);
      if (!data_error.empty()) j["data_dir_error"] = data_error;
      std::cout << j.dump(2) << "\n";
      return 0;
    }
    std::cout << "selfmodel " << version() << " (git " << git_revision() << ")\n";
    std::cout << "data dir: " << (data.empty() ? "not found: " + data_error : data) << "\n";
    std::cout << "libraries:\n";
    for (const auto& [name, v] : library_versions()) std::cout << "  " << name << ": " << v << "\n";
    return 0;
  });
}

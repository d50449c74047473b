#pragma once
// The commands on models: `import-osim`, `fit-surrogates`, `eval-paths`.

#include <string>

#include <CLI/CLI.hpp>

namespace gaitopt_app {

struct ModelCommands {
  CLI::App *import = nullptr, *fit = nullptr, *eval_paths = nullptr;
  std::string model_file, output;
  std::string surrogate_output = "surrogates.yaml";  ///< fit-surrogates -o
  int fit_samples = 1500;
  std::string ranges_file;
  double margin_deg = 10;
  bool model_ranges = false;  ///< fit-surrogates --model-ranges
  std::string coordinates_file, surrogate_file;
};

/// Adds the three subcommands to `app`; the returned object receives the parsed options.
ModelCommands& add_model_commands(CLI::App& app);

/// Runs the one that was parsed (exit code), or returns -1 when none was.
int run_model_command(const ModelCommands& c);

}  // namespace gaitopt_app

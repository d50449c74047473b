#pragma once
// `gaitopt fit-surrogates`: polynomial muscle-path surrogates for every muscle of a model, fit
// over the coordinates' ranges (or where a motion goes), written with a report beside them.

#include <string>

#include "core/muscle/surrogate.hpp"

namespace gaitopt {

struct SurrogateFitRequest {
  std::string model_file;   ///< gaitopt model YAML or OpenSim .osim
  std::string output_file;  ///< the coefficients (YAML); the report goes to OUTPUT.md
  int samples = 1500;       ///< per muscle
  /// A motion (.mot/.sto or CSV): each coordinate is sampled over its range there, widened by
  /// `margin_deg` (rotations) or 0.05 m, within the model's range. "" = the model's ranges.
  std::string ranges_file;
  double margin_deg = 10;
};

struct SurrogateFitSummary {
  std::string report;  ///< the Markdown report (also written to OUTPUT.md)
  int muscles = 0;
  int within_tolerance = 0;  ///< muscles whose length and moment-arm RMS errors are all ≤ tolerance
  double tolerance = 0;      ///< m
};

/// Fits every muscle over the coordinates it spans (the floating base and locked coordinates
/// excluded) and writes the coefficients and the report.
SurrogateFitSummary fit_model_surrogates(const SurrogateFitRequest& request);

}  // namespace gaitopt

#pragma once
// The muscle data of the Bhargava 2004 energy model (docs/formulation.md §2.8, §6.9): specific
// tension (for the muscle mass) and slow-twitch fraction per muscle.

#include <string>
#include <vector>

#include "core/io/model_file.hpp"
#include "core/io/yaml_reader.hpp"

namespace gaitopt {

/// Metabolic data of one muscle (docs/formulation.md §2.5, §2.8).
struct MetabolicMuscle {
  double specific_tension_mpa = 0;
  double slow_twitch_fraction = 0;
};

/// Per model muscle from a CSV `muscle,specific_tension_MPa,slow_twitch_fraction`, matched by
/// the muscle's name or, failing that, by the name without its side suffix (_r, _l); a muscle
/// without a row fails the spec at `key` of `where`.
std::vector<MetabolicMuscle> read_metabolic_table(const std::string& file, const ModelFile& model,
                                                  MapReader& where, const std::string& key);

}  // namespace gaitopt

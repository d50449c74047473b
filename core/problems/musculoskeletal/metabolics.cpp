#include "core/problems/musculoskeletal/metabolics.hpp"

#include "core/problems/musculoskeletal/named_rows.hpp"

namespace gaitopt {

std::vector<MetabolicMuscle> read_metabolic_table(const std::string& file, const ModelFile& model,
                                                  MapReader& where, const std::string& key) {
  const auto table = read_named_rows(file, {"specific_tension_MPa", "slow_twitch_fraction"}, where, key);
  std::vector<MetabolicMuscle> out;
  for (const Muscle& m : model.muscles) {
    std::string base = m.name;
    if (base.size() > 2 && (base.ends_with("_l") || base.ends_with("_r"))) base.resize(base.size() - 2);
    const auto it = table.count(m.name) ? table.find(m.name) : table.find(base);
    if (it == table.end()) {
      where.fail(key, fmt::format("{} has no row for muscle '{}' (nor '{}')", file, m.name, base));
    }
    out.push_back({it->second[0], it->second[1]});
  }
  return out;
}

}  // namespace gaitopt

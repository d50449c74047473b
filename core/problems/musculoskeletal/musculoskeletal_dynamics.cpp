#include "core/problems/musculoskeletal/musculoskeletal_dynamics.hpp"

#include <map>

#include "core/common/error.hpp"

namespace gaitopt {

MusculoskeletalDynamics::MusculoskeletalDynamics(std::string name, const ModelFile& model,
                                                 std::vector<MuscleSurrogate> surrogates,
                                                 bool paper_friction_min)
    : name_(std::move(name)), model_(model), surrogates_(std::move(surrogates)),
      contacts_(model.contacts), dofs_(model.model.dofs()),
      n_dof_(static_cast<int>(dofs_.size())), n_muscle_(static_cast<int>(model.muscles.size())) {
  for (ContactSphere& c : contacts_) c.parameters.paper_friction_min = paper_friction_min;
  if (surrogates_.size() != model.muscles.size()) {
    throw Error(fmt::format("{}: {} surrogates for {} muscles", name_, surrogates_.size(),
                            model.muscles.size()));
  }
  dof_of_.assign(model.model.coordinates.size(), -1);
  for (int k = 0; k < n_dof_; ++k) dof_of_[dofs_[k]] = k;
  for (std::size_t i = 0; i < surrogates_.size(); ++i) {
    if (surrogates_[i].muscle != model.muscles[i].name) {
      throw Error(fmt::format("{}: surrogate {} is for '{}', muscle {} is '{}'", name_, i,
                              surrogates_[i].muscle, i, model.muscles[i].name));
    }
    // A surrogate fitted with a coordinate the model (or the spec, model.lock) holds is
    // evaluated on the slice at the held value: exact for the polynomial, no re-fit needed.
    std::map<int, double> held;
    for (int c : surrogates_[i].coordinates) {
      if (dof_of_[c] < 0) held[c] = model.model.coordinates[c].default_value;
    }
    if (!held.empty()) surrogates_[i] = hold_coordinates(surrogates_[i], held);
  }
}

}  // namespace gaitopt

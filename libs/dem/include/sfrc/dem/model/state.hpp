#pragma once
// The dynamic state of a model (positions, velocities, orientations, angular velocities, and
// every bond set's reference state and history) to and from an HDF5 group: checkpoints and the
// final state of a run. Bonds keep L0, their reference directions and their intact/broken state.
#include "sfrc/dem/model/model.hpp"

namespace sfrc::io {
class Group;
}

namespace sfrc::dem {

void save_model_state(io::Group& g, const Model& model);
// The model must have been built from the same inputs (same particle and bond counts).
void load_model_state(const io::Group& g, Model& model);

}  // namespace sfrc::dem

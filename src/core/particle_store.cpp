#include "core/particle_store.hpp"

namespace virial {

template class ParticleStore<1>;
template class ParticleStore<2>;
template class ParticleStore<3>;

}  // namespace virial

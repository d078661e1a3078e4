#include "instantiate.hpp"
namespace soildem {
SOILDEM_PROTOCOL_COHESION(LSD, None)
SOILDEM_PROTOCOL_COHESION(LSD, Linear)
SOILDEM_PROTOCOL_COHESION(LSD, Coulomb)
}  // namespace soildem

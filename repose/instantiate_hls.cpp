#include "instantiate.hpp"
namespace soildem {
SOILDEM_PROTOCOL_COHESION(HLS, None)
SOILDEM_PROTOCOL_COHESION(HLS, Linear)
SOILDEM_PROTOCOL_COHESION(HLS, Coulomb)
}  // namespace soildem

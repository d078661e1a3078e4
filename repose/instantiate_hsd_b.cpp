#include "instantiate.hpp"
namespace soildem {
SOILDEM_PROTOCOL_COHESION(HSD, Coulomb)
SOILDEM_PROTOCOL_ROLLING(HSD, Coulomb, JKR)
SOILDEM_PROTOCOL_COHESION(HSD, Mindlin)
SOILDEM_PROTOCOL_ROLLING(HSD, Mindlin, JKR)
}  // namespace soildem

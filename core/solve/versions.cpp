// The SUNDIALS version for provenance; kept here because only solve/ includes SUNDIALS headers.
#include <sundials/sundials_config.h>

#include "core/solve/integrator.hpp"

namespace magpend {
const char* SundialsVersion() { return SUNDIALS_VERSION; }
}  // namespace magpend

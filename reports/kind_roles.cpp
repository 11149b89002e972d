#include "reports/kind_roles.hpp"

namespace magpend::report {

Role RoleOf(const std::vector<KindRole>& roles, const std::string& kind) {
  for (const KindRole& r : roles)
    if (r.kind == kind) return r.role;
  return {};
}

}  // namespace magpend::report

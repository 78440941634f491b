#include "dem_fem/def/values.h"

#include <algorithm>
#include <cmath>

namespace voidspan::dem {

double EnergyLedger::residual() const {
  return (work_gravity + work_walls + work_size_change + work_sheet_loads) -
         ((kinetic() - initial_kinetic) + (elastic_contact - initial_elastic) + friction_dissipation +
          viscous_dissipation + local_damping_dissipation + contact_time_centring + sheet_stored_and_lost() + support_elastic + removed_energy);
}

double EnergyLedger::relative_residual() const {
  const double in =
      std::fabs(work_gravity) + std::fabs(work_walls) + std::fabs(work_size_change) + std::fabs(work_sheet_loads);
  const double out = std::fabs(kinetic() - initial_kinetic) + std::fabs(elastic_contact - initial_elastic) +
                     friction_dissipation + viscous_dissipation + local_damping_dissipation +
                     std::fabs(contact_time_centring) + sheet_stored_and_lost() + support_elastic + std::fabs(removed_energy);
  const double scale = std::max(in, out);
  return scale > 0 ? std::fabs(residual()) / scale : 0.0;
}

}  // namespace voidspan::dem

#include "segrheo/analytic/solver_choice.hpp"

#include "segrheo/analytic/closed_forms.hpp"
#include "segrheo/format.hpp"

namespace segrheo {

SolverChoice choose_solver(const Case& c) {
  if (c.solver.method != "auto") return {c.solver.method, ""};
  const SolverSettings defaults;
  if (!c.output.times.empty()) return {"transient", "output.times asks for snapshots in time"};
  if (c.solver.t_end != defaults.t_end)
    return {"transient", "solver.t_end = " + fmt_g(c.solver.t_end) + " asks for a time"};
  if (c.initial.composition != InitialSettings{}.composition)
    return {"transient", "initial.composition: " + c.initial.composition +
                             " matters only in time (the steady state depends on the mass alone)"};
  if (c.solver.momentum == "inertial")
    return {"transient", "solver.momentum: inertial (a start from rest) is a question in time"};
  if (c.mixture.multicomponent())
    return {"steady", std::to_string(c.mixture.species.size()) +
                          " species have no closed form: the steady finite-volume problem is "
                          "solved (its Newton iteration started from the time stepping's state)"};
  if (const ClosedForm* form = find_closed_form(c))
    return {"closed_form", form->segregation + " + " + form->diffusion + " has a closed form (" +
                               form->equation + ")"};
  if (c.mixture.density_ratio != 1.0)
    return {"steady", "mixture.density_ratio = " + fmt_g(c.mixture.density_ratio) +
                          " makes the pressure non-linear in depth, which no closed form assumes: "
                          "the steady finite-volume problem is solved directly"};
  return {"steady", c.segregation.model + " + " + c.diffusion.model +
                        " has no closed form: the steady finite-volume problem is solved directly"};
}

}  // namespace segrheo

#include "analytical/design.h"

namespace voidspan::analytical {

const char* to_string(Method m) {
  switch (m) {
    case Method::briancon_villard: return "briancon_villard";
    case Method::fixed_ends: return "fixed_ends";
    case Method::giroud: return "giroud";
    case Method::bs8006: return "bs8006";
    case Method::rafael_inverse: return "rafael_inverse";
  }
  return "?";
}

const char* to_string(Regime r) {
  switch (r) {
    case Regime::elastic: return "elastic";
    case Regime::elasto_plastic: return "elasto-plastic";
    case Regime::sliding: return "sliding";
    case Regime::none: return "none";
  }
  return "?";
}

const char* to_string(Status s) {
  switch (s) {
    case Status::ok: return "ok";
    case Status::ok_with_sliding: return "ok_with_sliding";
    case Status::anchorage_failure: return "anchorage_failure";
    case Status::no_solution: return "no_solution";
  }
  return "?";
}

}  // namespace voidspan::analytical

// Input errors of the sheet part (mesh, fibre families, supports, sheet properties).
// The message names the offending item ("fibres[1].stiffness_N_per_m",
// "mesh.triangles[12]", "mesh file 'a.txt' line 7") so the caller can map it to the
// config's JSON pointer; field() returns that item alone.
#pragma once

#include <stdexcept>
#include <string>
#include <utility>

namespace voidspan::dem {

class SheetError : public std::runtime_error {
 public:
  SheetError(std::string field, const std::string& rule)
      : std::runtime_error(field + ": " + rule), field_(std::move(field)) {}
  /// The item the message is about (first one when a message lists several).
  const std::string& field() const { return field_; }

 private:
  std::string field_;
};

}  // namespace voidspan::dem

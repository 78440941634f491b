#include "report_writer.h"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "design_output.h"
#include "version.h"

namespace voidspan::cli {
namespace {

namespace an = voidspan::analytical;

std::string num(double v) {
  if (std::isnan(v)) return "n/a";
  if (std::isinf(v)) return v > 0 ? "infinite" : "-infinite";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

void side_rows(std::ostringstream& out, const char* name, const an::AnchorSideResult& s) {
  out << "| " << name << " | " << an::to_string(s.regime);
  for (const auto& f : side_scalar_fields()) out << " | " << num(side_value(f, s));
  out << " |\n";
}

void method_section(std::ostringstream& out, const an::DesignResult& r) {
  out << "## Method `" << an::to_string(r.method) << "`\n\n"
      << "Status: **" << an::to_string(r.status) << "**";
  if (!r.status_reason.empty()) out << " (" << r.status_reason << ")";
  if (an::has_equilibrium(r.status) && !r.surface_settlement_note.empty())
    out << "\n\nSurface settlement: " << r.surface_settlement_note
        << "; `surface_settlement_raw_m` keeps the raw balance.";
  out << "\n\n### Assumptions and switches used\n\n";
  if (r.assumptions.empty()) out << "- (the method reported none)\n";
  for (const auto& a : r.assumptions) out << "- " << a << "\n";

  out << "\n### Results\n\n| output | value |\n|---|---|\n";
  for (const auto& f : design_scalar_fields()) out << "| " << f.key << " | " << num(field_value(f, r)) << " |\n";

  out << "\n### Anchorages\n\n| side | regime";
  for (const auto& f : side_scalar_fields()) out << " | " << f.key;
  out << " |\n|---|---";
  for (std::size_t i = 0; i < side_scalar_fields().size(); ++i) out << "|---";
  out << "|\n";
  side_rows(out, "left", r.left);
  side_rows(out, "right", r.right);

  out << "\n### Checks\n\n";
  if (r.checks.empty()) {
    out << "No check was requested (no strength, strain or settlement limit in the config).\n\n";
    return;
  }
  out << "Margin = 1 - value/limit; a check passes when the margin is >= 0.\n\n"
      << "| check | compares | value | limit | margin | result |\n|---|---|---|---|---|---|\n";
  for (const auto& c : r.checks) {
    // Tensions read in kN/m like every other tension of the report.
    const bool tension = c.unit == "N/m";
    const double scale = tension ? 1e-3 : 1.0;
    const std::string unit = tension ? " kN/m" : (c.unit.empty() ? "" : " " + c.unit);
    out << "| " << c.name << " | " << c.formula << " | " << num(c.value * scale) << unit << " | "
        << num(c.limit * scale) << unit << " | " << num(c.margin) << " | " << (c.passed ? "pass" : "**FAIL**") << " |\n";
  }
  out << "\n";
}

}  // namespace

std::string design_report_md(const DesignConfig& cfg, const std::string& source,
                             const std::vector<an::DesignResult>& results,
                             const std::vector<std::string>& files) {
  std::ostringstream out;
  out << "# voidspan design report\n\n";
  if (!cfg.title.empty()) out << "**" << cfg.title << "**\n\n";
  out << "- voidspan " << kVersion << "\n- config: `" << source << "`\n- method: `" << cfg.method_name
      << "`\n";
  for (const auto& s : cfg.skipped) out << "- skipped: " << s << "\n";
  for (const auto& w : cfg.warnings) out << "- **config warning**: " << w << "\n";
  out << "\nEvery input below is the value used, defaults included (engineering units as in the "
         "config; the analytical methods work in SI).\n\n```json\n"
      << cfg.resolved.dump(2) << "\n```\n\n";
  for (const auto& r : results) method_section(out, r);
  out << "## Files\n\nThe .svg and .png plots are drawn by gnuplot when it is installed; the .gp "
         "scripts redraw them (`gnuplot NAME.gp` in this folder).\n\n";
  for (const auto& f : files) out << "- `" << f << "`\n";
  return out.str();
}

}  // namespace voidspan::cli

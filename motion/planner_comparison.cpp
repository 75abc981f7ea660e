#include "motion/planner_comparison.hpp"

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

namespace asmplan::motion {

namespace {

using nlohmann::json;

json mean_std_json(const MeanStd& m) {
  if (m.count == 0) return nullptr;
  return {{"mean", m.mean}, {"std", m.sd}, {"count", m.count}};
}

json row_json(const PlannerRow& row) {
  const SectionSummary& s = row.section;
  const OrderSummary& o = row.orders;
  return {{"planner", row.planner},
          {"plans", s.plans},
          {"blocked", s.blocked},
          {"solved", s.solved},
          {"solved_by_fallback", s.by_fallback},
          {"us", mean_std_json(s.us)},
          {"contact_share", mean_std_json(s.contact_share)},
          {"seconds", s.seconds},
          {"available_rate", o.available_rate},
          {"available_trials", o.available_trials},
          {"trials", o.trials},
          {"f_u", o.f_u ? mean_std_json(*o.f_u) : json(nullptr)}};
}

/// "0.1234 +- 0.0050", or "-" for no values.
std::string mean_std_text(const std::optional<MeanStd>& m) {
  if (!m || m->count == 0) return "-";
  char text[64];
  std::snprintf(text, sizeof text, "%.4g +- %.2g", m->mean, m->sd);
  return text;
}

}  // namespace

MeanStd mean_and_std(const std::vector<double>& values) {
  MeanStd out;
  out.count = values.size();
  if (values.empty()) return out;
  double sum = 0.0;
  for (double v : values) sum += v;
  out.mean = sum / static_cast<double>(values.size());
  double squares = 0.0;
  for (double v : values) squares += (v - out.mean) * (v - out.mean);
  out.sd = std::sqrt(squares / static_cast<double>(values.size()));
  return out;
}

SectionSummary summarise_section(const Algorithm2Result& result, const std::string& planner) {
  SectionSummary s;
  s.plans = result.plans.size();
  s.seconds = result.seconds;
  std::vector<double> us, contact;
  for (const PlannedSubassembly& p : result.plans) {
    if (p.planner.empty()) ++s.blocked;  // blocked_start: no planner ran
    if (!p.solved) continue;
    (p.planner == planner ? s.solved : s.by_fallback) += 1;
    us.push_back(p.us);
    contact.push_back(p.contact_share);
  }
  s.us = mean_and_std(us);
  s.contact_share = mean_and_std(contact);
  return s;
}

std::string planner_comparison_json(const ComparisonRun& run, const std::vector<PlannerRow>& rows) {
  const Algorithm2Options& m = run.motion;
  json out_rows = json::array();
  for (const PlannerRow& row : rows) out_rows.push_back(row_json(row));
  const json doc = {{"format", kPlannerComparisonFormat},
                    {"version", kPlannerComparisonVersion},
                    {"tool_version", ASMPLAN_VERSION},
                    {"input", run.input},
                    {"relations", run.relations},
                    {"compared", "planner"},
                    {"motion",
                     {{"placements", m.placements},
                      {"max_context", m.max_context},
                      {"iterations", m.iterations},
                      {"time_limit", m.time_limit},
                      {"particles", m.particles},
                      {"gamma", m.gamma >= 0.0 ? json(m.gamma) : json(nullptr)},
                      {"fallback", m.fallback},
                      {"fallback_iterations", m.fallback_iterations},
                      {"seed", m.seed}}},
                    {"sequence",
                     {{"trials", run.trials},
                      {"generations", run.generations},
                      {"population", run.population},
                      {"optimised", run.optimised},
                      {"feasibility", run.feasibility},
                      {"seed", run.seed}}},
                    {"rows", std::move(out_rows)}};
  return doc.dump(2) + "\n";
}

std::string planner_comparison_table(const std::vector<PlannerRow>& rows) {
  std::string out;
  char line[256];
  std::snprintf(line, sizeof line, "%-15s %6s %7s %9s %8s %14s %-20s %10s %-20s\n", "planner", "plans", "solved",
                "fallback", "time s", "contact share", "US mean +- sd", "available", "f_u mean +- sd");
  out += line;
  for (const PlannerRow& r : rows) {
    const SectionSummary& s = r.section;
    char share[32] = "-";
    if (s.contact_share.count > 0) std::snprintf(share, sizeof share, "%.1f %%", 100.0 * s.contact_share.mean);
    std::snprintf(line, sizeof line, "%-15s %6zu %7zu %9zu %8.1f %14s %-20s %8.1f %% %-20s\n", r.planner.c_str(), s.plans,
                  s.solved, s.by_fallback, s.seconds, share, mean_std_text(s.us).c_str(), 100.0 * r.orders.available_rate,
                  mean_std_text(r.orders.f_u).c_str());
    out += line;
  }
  return out;
}

}  // namespace asmplan::motion

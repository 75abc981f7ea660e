#include "apps/report/plots.hpp"

#include <graphviz/cgraph.h>
#include <graphviz/gvc.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "apps/report/pictures.hpp"
#include "relations/relations_io.hpp"

namespace asmplan::report {

namespace {
/// Plot frame in SVG user units: the drawing area's size and the margin for ticks and titles.
constexpr double kPlotSize = 260.0, kMargin = 48.0;

std::string number(double value, int digits = 3) {
  char text[32];
  std::snprintf(text, sizeof text, "%.*g", digits, value);
  return text;
}

/// [lo, hi] padded by 5 %, never empty.
std::pair<double, double> padded_range(const std::vector<double>& values) {
  double lo = *std::min_element(values.begin(), values.end());
  double hi = *std::max_element(values.begin(), values.end());
  if (hi - lo < 1e-12) lo -= 0.5, hi += 0.5;
  const double pad = 0.05 * (hi - lo);
  return {lo - pad, hi + pad};
}

std::vector<double> column(const ParetoFront& front, std::size_t objective) {
  std::vector<double> values;
  for (const auto& row : front.values) values.push_back(row[objective]);
  return values;
}

std::string scatter_svg(const ParetoFront& front, std::size_t a, std::size_t b,
                        const std::optional<std::vector<double>>& chosen) {
  std::vector<double> xs = column(front, a), ys = column(front, b);
  if (chosen) xs.push_back((*chosen)[a]), ys.push_back((*chosen)[b]);
  const auto [x0, x1] = padded_range(xs);
  const auto [y0, y1] = padded_range(ys);
  auto px = [&](double x) { return kMargin + (x - x0) / (x1 - x0) * kPlotSize; };
  auto py = [&](double y) { return 10.0 + (1.0 - (y - y0) / (y1 - y0)) * kPlotSize; };
  std::ostringstream svg;
  const double width = kMargin + kPlotSize + 12.0, height = kPlotSize + 10.0 + kMargin;
  svg << "<svg class=\"pareto-plot\" xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 " << width << ' ' << height
      << "\" width=\"" << width << "\" height=\"" << height << "\" role=\"img\">\n"
      << "<rect x=\"" << kMargin << "\" y=\"10\" width=\"" << kPlotSize << "\" height=\"" << kPlotSize
      << "\" fill=\"none\" stroke=\"#444\"/>\n";
  for (int t = 0; t <= 4; ++t) {
    const double xv = x0 + (x1 - x0) * t / 4.0, yv = y0 + (y1 - y0) * t / 4.0;
    svg << "<text x=\"" << px(xv) << "\" y=\"" << 10.0 + kPlotSize + 14.0 << "\" font-size=\"10\" text-anchor=\"middle\">"
        << number(xv) << "</text>\n<text x=\"" << kMargin - 4.0 << "\" y=\"" << py(yv) + 3.0
        << "\" font-size=\"10\" text-anchor=\"end\">" << number(yv) << "</text>\n";
  }
  svg << "<text x=\"" << kMargin + kPlotSize / 2.0 << "\" y=\"" << height - 6.0 << "\" font-size=\"12\" text-anchor=\"middle\">"
      << escape(front.objectives[a]) << "</text>\n<text transform=\"translate(12," << 10.0 + kPlotSize / 2.0
      << ") rotate(-90)\" font-size=\"12\" text-anchor=\"middle\">" << escape(front.objectives[b]) << "</text>\n";
  for (std::size_t r = 0; r < front.values.size(); ++r)
    svg << "<circle class=\"marker\" cx=\"" << px(front.values[r][a]) << "\" cy=\"" << py(front.values[r][b])
        << "\" r=\"4\" fill=\"#1f77b4\" fill-opacity=\"0.7\"><title>" << escape(front.orders[r]) << "</title></circle>\n";
  if (chosen)
    svg << "<circle class=\"chosen\" cx=\"" << px((*chosen)[a]) << "\" cy=\"" << py((*chosen)[b])
        << "\" r=\"8\" fill=\"none\" stroke=\"#d62728\" stroke-width=\"2\"><title>the plan's order</title></circle>\n";
  svg << "</svg>";
  return svg.str();
}

/// Graphviz context and graph released in reverse order.
struct GraphvizRun {
  GVC_t* context = gvContext();
  Agraph_t* graph = nullptr;
  bool laid_out = false;
  ~GraphvizRun() {
    if (laid_out) gvFreeLayout(context, graph);
    if (graph) agclose(graph);
    gvFreeContext(context);
  }
};

/// Sets an attribute of a node or edge (cgraph's API takes mutable strings).
void set_attribute(void* object, const char* name, const std::string& value) {
  agsafeset(object, const_cast<char*>(name), const_cast<char*>(value.c_str()), const_cast<char*>(""));
}

/// Drops the XML declaration and DOCTYPE Graphviz writes before `<svg`, for inlining in HTML.
std::string inline_svg(const std::string& document) {
  const std::size_t start = document.find("<svg");
  if (start == std::string::npos) throw std::runtime_error("Graphviz wrote no <svg> element");
  return document.substr(start);
}
}  // namespace

std::string escape(const std::string& text) {
  std::string out;
  for (const char c : text) {
    if (c == '&') out += "&amp;";
    else if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '"') out += "&quot;";
    else out += c;
  }
  return out;
}

std::vector<std::string> pareto_svgs(const ParetoFront& front, const std::optional<std::vector<double>>& chosen) {
  std::vector<std::string> plots;
  if (front.values.empty()) return plots;
  const std::size_t m = front.objectives.size();
  if (m == 1) return {scatter_svg(front, 0, 0, chosen)};
  for (std::size_t a = 0; a < m; ++a)
    for (std::size_t b = a + 1; b < m; ++b) plots.push_back(scatter_svg(front, a, b, chosen));
  return plots;
}

namespace {

/// One bar of a bar panel: its name under it, its value (none: no bar, a dash), an optional
/// +- error and the hover title.
struct Bar {
  std::string name;
  std::optional<double> value;
  double error = 0.0;
  std::string title;
};

// kTop leaves room for the value written above a full bar.
constexpr double kBar = 44.0, kBarGap = 22.0, kBarTop = 22.0;

double bar_panel_width(std::size_t bars) { return static_cast<double>(bars) * (kBar + kBarGap) + kBarGap; }

/** A bar panel whose frame starts at x = `left` + kMargin: the axis 0..`top` with five grid
 *  lines labelled `top` x t / 4 in `unit` x `scale`, `title` along the y axis, and per bar a
 *  `<rect class="bar">` with its title, its value written above it (and a `<line class="error-bar">`
 *  of +- error when error > 0), its name below. */
void bar_panel(std::ostringstream& svg, double left, const std::string& title, double top, double scale,
               const std::string& unit, const std::vector<Bar>& bars) {
  const double x0 = left + kMargin, width = bar_panel_width(bars.size());
  auto py = [&](double v) { return kBarTop + (1.0 - std::min(v, top) / top) * kPlotSize; };
  for (int t = 0; t <= 4; ++t) {
    const double v = top * t / 4.0;
    svg << "<line x1=\"" << x0 << "\" y1=\"" << py(v) << "\" x2=\"" << x0 + width << "\" y2=\"" << py(v)
        << "\" stroke=\"#ddd\"/>\n<text x=\"" << x0 - 4.0 << "\" y=\"" << py(v) + 3.0
        << "\" font-size=\"10\" text-anchor=\"end\">" << number(v * scale) << unit << "</text>\n";
  }
  svg << "<rect x=\"" << x0 << "\" y=\"" << kBarTop << "\" width=\"" << width << "\" height=\"" << kPlotSize
      << "\" fill=\"none\" stroke=\"#444\"/>\n<text transform=\"translate(" << left + 12.0 << "," << kBarTop + kPlotSize / 2.0
      << ") rotate(-90)\" font-size=\"12\" text-anchor=\"middle\">" << escape(title) << "</text>\n";
  for (std::size_t r = 0; r < bars.size(); ++r) {
    const Bar& bar = bars[r];
    const double x = x0 + kBarGap + static_cast<double>(r) * (kBar + kBarGap), mid = x + kBar / 2.0;
    std::string text = "-";
    double text_y = py(0.0) - 4.0;
    if (bar.value) {
      const double v = *bar.value;
      svg << "<rect class=\"bar\" x=\"" << x << "\" y=\"" << py(v) << "\" width=\"" << kBar << "\" height=\""
          << py(0.0) - py(v) << "\" fill=\"#1f77b4\"><title>" << escape(bar.title) << "</title></rect>\n";
      if (bar.error > 0.0)
        svg << "<line class=\"error-bar\" x1=\"" << mid << "\" y1=\"" << py(std::max(0.0, v - bar.error)) << "\" x2=\"" << mid
            << "\" y2=\"" << py(v + bar.error) << "\" stroke=\"#222\" stroke-width=\"1.5\"/>\n";
      text = number(v * scale, 4) + unit;
      text_y = py(v + bar.error) - 4.0;
    }
    svg << "<text x=\"" << mid << "\" y=\"" << text_y << "\" font-size=\"11\" text-anchor=\"middle\">" << escape(text)
        << "</text>\n<text x=\"" << mid << "\" y=\"" << kBarTop + kPlotSize + 16.0
        << "\" font-size=\"12\" text-anchor=\"middle\">" << escape(bar.name) << "</text>\n";
  }
}

/// The opening tag of a bar plot of `panels` panels of `bars` bars each.
std::string bar_plot_open(const std::string& css_class, std::size_t panels, std::size_t bars) {
  const double width = static_cast<double>(panels) * (kMargin + bar_panel_width(bars) + 12.0);
  const double height = kPlotSize + kBarTop + kMargin;
  std::ostringstream svg;
  svg << "<svg class=\"" << css_class << "\" xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 " << width << ' ' << height
      << "\" width=\"" << width << "\" height=\"" << height << "\" role=\"img\">\n";
  return svg.str();
}

}  // namespace

std::string rate_bars_svg(const RateComparison& comparison) {
  std::vector<Bar> bars;
  for (std::size_t r = 0; r < comparison.names.size(); ++r)
    bars.push_back({comparison.names[r], comparison.rates[r], 0.0,
                    comparison.names[r] + ": " + number(100.0 * comparison.rates[r], 4) + " % of " +
                        std::to_string(comparison.trials[r]) + " trials"});
  std::ostringstream svg;
  svg << bar_plot_open("rate-plot", 1, bars.size());
  bar_panel(svg, 0.0, "available rate", 1.0, 100.0, " %", bars);
  svg << "</svg>";
  return svg.str();
}

std::string planner_bars_svg(const PlannerComparison& comparison) {
  std::vector<Bar> rates, shares, scores;
  double us_top = 1.0;  // the RRT family's US; higher when a planner's mean + sd exceeds it
  for (const PlannerComparison::Row& row : comparison.rows) {
    rates.push_back({row.planner, row.available_rate, 0.0,
                     row.planner + ": " + number(100.0 * row.available_rate, 4) + " % of " + std::to_string(row.trials) + " trials"});
    // A planner that solved nothing has neither: a dash in those panels.
    shares.push_back({row.planner, row.contact_share, 0.0,
                      row.planner + ": " + number(100.0 * row.contact_share.value_or(0.0), 4) + " % of the policies' beliefs in contact"});
    scores.push_back({row.planner, std::nullopt, 0.0, ""});
    if (row.us) {
      scores.back() = {row.planner, row.us->first, row.us->second,
                       row.planner + ": US " + number(row.us->first, 4) + " +- " + number(row.us->second, 3)};
      us_top = std::max(us_top, row.us->first + row.us->second);
    }
  }
  const double panel = kMargin + bar_panel_width(comparison.rows.size()) + 12.0;
  std::ostringstream svg;
  svg << bar_plot_open("planner-plot", 3, comparison.rows.size());
  bar_panel(svg, 0.0, "available rate", 1.0, 100.0, " %", rates);
  bar_panel(svg, panel, "contact states", 1.0, 100.0, " %", shares);
  bar_panel(svg, 2.0 * panel, "US (mean +- sd)", us_top, 1.0, "", scores);
  svg << "</svg>";
  return svg.str();
}

std::string part_graph_svg(const relations::RelationSet& relations) {
  const std::string dot = relations::part_graph_dot(relations);
  GraphvizRun run;
  run.graph = agmemread(dot.c_str());
  if (!run.graph) throw std::runtime_error("Graphviz could not read the part graph");
  for (Agnode_t* node = agfstnode(run.graph); node; node = agnxtnode(run.graph, node)) {
    const int index = std::stoi(agnameof(node));
    const auto& part = relations.parts[static_cast<std::size_t>(index)];
    set_attribute(node, "style", part.base ? "filled,bold" : "filled");
    set_attribute(node, "fillcolor", hex(label_colour(part.label)) + "60");
    for (Agedge_t* edge = agfstout(run.graph, node); edge; edge = agnxtout(run.graph, edge)) {
      const std::string label = agget(edge, const_cast<char*>("label"));
      const auto category = relations::parse_category(label.substr(0, label.find(' ')));
      if (category) set_attribute(edge, "color", hex(category_colour(*category)));
      set_attribute(edge, "fontsize", "10");
      set_attribute(edge, "penwidth", "2");
    }
  }
  if (gvLayout(run.context, run.graph, "dot") != 0) throw std::runtime_error("Graphviz layout failed");
  run.laid_out = true;
  char* data = nullptr;
  unsigned length = 0;
  if (gvRenderData(run.context, run.graph, "svg", &data, &length) != 0 || !data)
    throw std::runtime_error("Graphviz could not write SVG");
  const std::string svg(data, length);
  gvFreeRenderData(data);
  return inline_svg(svg);
}

std::string heat_map_svg(const relations::IntMatrix& matrix, const std::vector<relations::PartInfo>& parts,
                         int max_value, const std::string& colour) {
  const auto n = static_cast<int>(parts.size());
  constexpr double kCell = 22.0, kLabels = 56.0;
  const double size = kLabels + kCell * n + 4.0;
  std::ostringstream svg;
  svg << "<svg class=\"heat-map\" xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 " << size << ' ' << size
      << "\" width=\"" << size << "\" height=\"" << size << "\" role=\"img\">\n";
  for (int i = 0; i < n; ++i) {
    const std::string name = escape(parts[static_cast<std::size_t>(i)].name);
    svg << "<text x=\"" << kLabels - 4.0 << "\" y=\"" << kLabels + kCell * i + 15.0
        << "\" font-size=\"10\" text-anchor=\"end\">" << name << "</text>\n"
        << "<text transform=\"translate(" << kLabels + kCell * i + 14.0 << ',' << kLabels - 4.0
        << ") rotate(-60)\" font-size=\"10\">" << name << "</text>\n";
  }
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < n; ++k) {
      const int value = matrix(i, k);
      const double opacity = max_value > 0 ? std::clamp(double(value) / max_value, 0.0, 1.0) : 0.0;
      svg << "<rect x=\"" << kLabels + kCell * k << "\" y=\"" << kLabels + kCell * i << "\" width=\"" << kCell
          << "\" height=\"" << kCell << "\" fill=\"" << colour << "\" fill-opacity=\"" << number(opacity)
          << "\" stroke=\"#ccc\"><title>" << escape(parts[static_cast<std::size_t>(i)].name) << " / "
          << escape(parts[static_cast<std::size_t>(k)].name) << ": " << value << "</title></rect>\n";
      if (i != k)
        svg << "<text x=\"" << kLabels + kCell * k + kCell / 2.0 << "\" y=\"" << kLabels + kCell * i + 15.0
            << "\" font-size=\"10\" text-anchor=\"middle\">" << value << "</text>\n";
    }
  svg << "</svg>";
  return svg.str();
}

}  // namespace asmplan::report

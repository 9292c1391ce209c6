#pragma once
// report.html of a suite, beside report.md: the same tables plus what a page can do better —
// the histograms inline (Fig. 6), clearance per class, the paired-pass view (every agent passed
// in both variants of a scenario: nominal against biasing clearance, as a scatter plot and a
// table), safety and comfort, the solver's Table I, every run with links to its figure, profile,
// replay and summary, and per scenario its overlaid profile (Fig. 5) and both figures. Every
// table sorts by a click on its header.
//
// Self-contained: styles, script, data and the histograms are inline and nothing is fetched
// from the network. The runs' own figures are linked and shown (lazily, when a scenario is
// opened) from their run directories, so the page is read in the suite directory, where it is
// written; a file that does not exist is not linked.

#include <set>
#include <string>

#include "suite_report.h"

namespace clearance::sim {

struct ReportHtmlInputs {
  std::string histogram_svg;        ///< histogram.svg's content (inlined)
  std::set<std::string> files;      ///< files that exist, relative to the suite directory
};

std::string ReportHtml(const SuiteReport& r, const ReportHtmlInputs& inputs);

}  // namespace clearance::sim

#pragma once

// A report page from its template: each marker replaced once by its text, the page written to
// a stream piece by piece (the template, uPlot and the data are never copied into one string).

#include <initializer_list>
#include <ostream>
#include <string_view>

namespace sepdyn::io {

struct PageMarker {
  std::string_view name;  ///< as it appears in the template, e.g. "/*UPLOT_JS*/"
  std::string_view text;
  bool script = false;  ///< inside a script element: "</" is written "<\/", read the same
};

/// Writes `page_template` to `out` with every marker replaced by its text. Each marker must
/// appear in the template (checked).
void write_page(std::ostream& out,
                std::string_view page_template,
                std::initializer_list<PageMarker> markers);

}  // namespace sepdyn::io

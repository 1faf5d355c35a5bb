#include "page_template.hpp"

#include <algorithm>
#include <utility>
#include <vector>

#include "sepdyn/common/error.hpp"

namespace sepdyn::io {
namespace {

// "</" (as in "</script>") must not close the page's script: written as "<\/"
void write_script_safe(std::ostream& out, std::string_view text) {
  for (std::size_t from = 0;;) {
    const std::size_t at = text.find("</", from);
    if (at == std::string_view::npos) {
      out.write(text.data() + from, static_cast<std::streamsize>(text.size() - from));
      return;
    }
    out.write(text.data() + from, static_cast<std::streamsize>(at - from));
    out.write("<\\/", 3);
    from = at + 2;
  }
}

}  // namespace

void write_page(std::ostream& out,
                std::string_view page_template,
                std::initializer_list<PageMarker> markers) {
  std::vector<std::pair<std::size_t, const PageMarker*>> at;  // in the template's order
  for (const PageMarker& marker : markers) {
    const std::size_t position = page_template.find(marker.name);
    SEPDYN_DEMAND(position != std::string_view::npos);
    at.emplace_back(position, &marker);
  }
  std::sort(at.begin(), at.end());
  std::size_t from = 0;
  for (const auto& [position, marker] : at) {
    out.write(page_template.data() + from, static_cast<std::streamsize>(position - from));
    if (marker->script) {
      write_script_safe(out, marker->text);
    } else {
      out.write(marker->text.data(), static_cast<std::streamsize>(marker->text.size()));
    }
    from = position + marker->name.size();
  }
  out.write(page_template.data() + from, static_cast<std::streamsize>(page_template.size() - from));
}

}  // namespace sepdyn::io

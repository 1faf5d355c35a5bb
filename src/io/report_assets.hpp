#pragma once
// Private: the report template and uPlot, embedded at build time (cmake/embed_assets.cmake).

namespace sepdyn::report_assets {
extern const char* const kTemplate;
extern const char* const kSweepTemplate;  // a sweep's report (web/sweep.html)
extern const char* const kUplotJs;
extern const char* const kUplotCss;
}  // namespace sepdyn::report_assets

// The page the report fills in, embedded at build time from share/report/ (cmake/embed_text.cmake writes
// report_assets.cpp): the HTML with its style and the @@...@@ slots, and the page's own JavaScript.
#pragma once

namespace gaittune::report {

extern const char kReportTemplate[];  // share/report/report.html
extern const char kReportJs[];        // share/report/report.js

}  // namespace gaittune::report

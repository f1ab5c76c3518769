// Escaping text for XML, HTML and Markdown (JUnit reports, SVG metadata,
// report pages, sweep summaries), so text from input files is shown as text
// and never read as markup.
#ifndef SAFETRACK_SRC_BASE_XML_ESCAPE_H_
#define SAFETRACK_SRC_BASE_XML_ESCAPE_H_

#include <string>

namespace safetrack {

// Text with &, <, >, " and ' escaped (&apos; is valid in XML and HTML5) and
// the control characters XML 1.0 cannot hold replaced by '?'.
std::string EscapeXml(const std::string& text);

// Text for a Markdown line or table cell: the characters that can change
// meaning mid-line (including < and &, so no raw HTML) backslash-escaped,
// line breaks and tabs as spaces.
std::string EscapeMarkdown(const std::string& text);

}  // namespace safetrack

#endif  // SAFETRACK_SRC_BASE_XML_ESCAPE_H_

// Escaping text for XML and HTML (JUnit reports, SVG metadata, report
// pages), so text from input files is shown as text and never read as
// markup.
#ifndef SAFETRACK_SRC_BASE_XML_ESCAPE_H_
#define SAFETRACK_SRC_BASE_XML_ESCAPE_H_

#include <string>

namespace safetrack {

// Text with &, <, >, " and ' escaped (&apos; is valid in XML and HTML5) and
// the control characters XML 1.0 cannot hold replaced by '?'.
std::string EscapeXml(const std::string& text);

}  // namespace safetrack

#endif  // SAFETRACK_SRC_BASE_XML_ESCAPE_H_

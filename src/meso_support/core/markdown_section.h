// Sections of a Markdown document, as the benchmarks keep their tables in docs/PERFORMANCE.md:
// a section runs from its "## " heading line to the next "## " heading (or the end).
#pragma once

#include <meso/core/result.h>

#include <string>

namespace meso {

// `doc` with the section that starts at the line `heading` (e.g. "## Inverse displacement")
// replaced by `section`, which should start with that heading and end with a newline. A heading
// matches only a whole line, so "## Inverse displacement" does not match
// "## Inverse displacement (CPU reference marchers)". If there is no such section, `section` is
// appended after one blank line.
std::string replaceMarkdownSection(const std::string& doc, const std::string& heading,
                                   const std::string& section);

// `doc` with the generated block of a section replaced: the text from the line `begin` to the
// line `end` (both marker lines, e.g. HTML comments) inside the section that starts at the line
// `heading` becomes `block`, which should start with `begin` and end with `end`. Hand-written
// prose around the block stays. Without the markers the block goes at the end of the section;
// without the section, the heading and the block are appended after one blank line.
std::string replaceMarkedBlock(const std::string& doc, const std::string& heading,
                               const std::string& begin, const std::string& end,
                               const std::string& block);

// Reads the Markdown file at `path` (a missing file counts as "# Performance\n"), replaces the
// section as above and writes the file back atomically. Output error naming `path` on failure.
Status replaceMarkdownSectionInFile(const std::string& path, const std::string& heading,
                                    const std::string& section);

} // namespace meso

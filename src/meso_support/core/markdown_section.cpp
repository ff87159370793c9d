#include <meso_support/core/markdown_section.h>

#include <meso/core/atomic_file.h>

#include <fstream>
#include <span>
#include <sstream>

namespace meso {

namespace {

// Offset of the line that is exactly `line`, or npos.
size_t findLine(const std::string& doc, const std::string& line, size_t from = 0) {
    for (size_t at = doc.find(line, from); at != std::string::npos; at = doc.find(line, at + 1)) {
        const bool starts = at == 0 || doc[at - 1] == '\n';
        const size_t end = at + line.size();
        const bool ends = end == doc.size() || doc[end] == '\n';
        if (starts && ends) return at;
    }
    return std::string::npos;
}

} // namespace

std::string replaceMarkdownSection(const std::string& doc, const std::string& heading,
                                   const std::string& section) {
    const size_t start = findLine(doc, heading);
    if (start == std::string::npos) {
        std::string out = doc;
        if (!out.empty() && out.back() != '\n') out += '\n';
        if (!out.empty()) out += '\n';
        return out + section;
    }
    const size_t next = doc.find("\n## ", start + heading.size());
    std::string out = doc.substr(0, start) + section;
    if (next != std::string::npos) {
        if (!out.empty() && out.back() != '\n') out += '\n';
        out += '\n' + doc.substr(next + 1);
    }
    return out;
}

std::string replaceMarkedBlock(const std::string& doc, const std::string& heading,
                               const std::string& begin, const std::string& end,
                               const std::string& block) {
    const size_t start = findLine(doc, heading);
    if (start == std::string::npos)
        return replaceMarkdownSection(doc, heading, heading + "\n\n" + block + "\n");
    size_t sectionEnd = doc.find("\n## ", start + heading.size());
    sectionEnd = sectionEnd == std::string::npos ? doc.size() : sectionEnd + 1;
    const size_t from = findLine(doc, begin, start);
    const size_t to = from == std::string::npos ? std::string::npos : findLine(doc, end, from);
    if (from != std::string::npos && to != std::string::npos && to < sectionEnd)
        return doc.substr(0, from) + block + doc.substr(to + end.size());
    // No block yet: at the end of the section, after one blank line.
    std::string head = doc.substr(0, sectionEnd);
    while (!head.empty() && head.back() == '\n') head.pop_back();
    return head + "\n\n" + block + "\n" +
           (sectionEnd < doc.size() ? "\n" + doc.substr(sectionEnd) : "");
}

Status replaceMarkdownSectionInFile(const std::string& path, const std::string& heading,
                                    const std::string& section) {
    std::string doc = "# Performance\n";
    if (std::ifstream in(path); in) {
        std::stringstream text;
        text << in.rdbuf();
        doc = text.str();
    }
    const std::string updated = replaceMarkdownSection(doc, heading, section);
    return writeFileAtomically(path, std::span<const char>(updated.data(), updated.size()));
}

} // namespace meso

#include "input/key_reference.hpp"

#include <algorithm>
#include <cctype>

#include "input/key_list.hpp"

namespace crushbox {
namespace {

const char* intro =
    "# Scenario keys\n"
    "\n"
    "<!-- written by `crushbox keys` (make docs); edit the key lists in src/model/scenario.hpp, not this file -->\n"
    "\n"
    "Every key of a scenario file, with its default. All quantities are SI (m, kg, s, N, Pa), angles\n"
    "in degrees; discs are `material.thickness` thick, so forces are N per metre of thickness. A\n"
    "scenario writes only what differs from the defaults; `crushbox check FILE.yaml` prints the\n"
    "resolved scenario with every default filled in, and `--set KEY=VALUE` overrides one key\n"
    "(`piles.0.depth=0.15`: list items by their index).\n"
    "\n"
    "- **method**: the `solver.method` that reads the key. A key of the other method, written in the\n"
    "  file or by `--set`, is ignored with a warning.\n"
    "- **shapes**: pile keys that only some `shape`s use. Writing one for another shape is an error\n"
    "  (`vertices` under `shape: flat`, say), as is an unknown key.\n"
    "- Lists of choices say `one of:`; any other word is an error.\n";

std::string spaced_choices(const char* choices)
{
    std::string s(choices);
    std::string out;
    for (char c : s) out += c == '|' ? std::string(", ") : std::string(1, c);
    return out;
}

std::string code(const std::string& s) { return "`" + s + "`"; }

// Markdown would take <name> for a tag
std::string escaped(const std::string& s)
{
    std::string out;
    for (char c : s) out += c == '<' ? "&lt;" : c == '>' ? "&gt;" : std::string(1, c);
    return out;
}

// a sentence: capital first letter, full stop
std::string sentence(std::string s)
{
    if (!s.empty()) s[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(s[0])));
    return escaped(s) + ".";
}

std::string heading(const SectionEntry& section)
{
    return "## " + (section.path.empty() ? std::string("Top level") : code(section.path)) + "\n\n" +
           sentence(section.meaning) + "\n";
}

} // namespace

std::string key_reference_markdown()
{
    const Scenario defaults;
    const KeyList list = list_keys(defaults, "N");
    std::string md = intro;
    for (const SectionEntry& section : list.sections) {
        std::vector<const KeyEntry*> rows;
        for (const KeyEntry& k : list.keys)
            if (k.section == section.path) rows.push_back(&k);
        md += "\n" + heading(section);
        if (rows.empty()) continue;
        const bool shapes = std::any_of(rows.begin(), rows.end(), [](const KeyEntry* k) { return k->doc.shapes; });
        md += shapes ? "\n| key | default | unit | method | shapes | meaning |\n|---|---|---|---|---|---|\n"
                     : "\n| key | default | unit | method | meaning |\n|---|---|---|---|---|\n";
        for (const KeyEntry* k : rows) {
            std::string meaning = k->doc.meaning;
            if (k->doc.choices) meaning += " (one of: " + spaced_choices(k->doc.choices) + ")";
            md += "| " + code(k->path) + " | " + code(k->value) + " | " + k->doc.unit + " | " + method_name(k->doc.method) +
                  " | ";
            if (shapes) md += (k->doc.shapes ? spaced_choices(k->doc.shapes) : std::string("all")) + " | ";
            md += escaped(meaning) + " |\n";
        }
    }
    return md;
}

} // namespace crushbox

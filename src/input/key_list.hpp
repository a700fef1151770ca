#pragma once
// Every key of a scenario as a flat list, in file order, with its KeyDoc and its value as YAML text:
// what `crushbox keys` prints and what the ignored-key warnings walk (one source: describe()).
#include <string>
#include <vector>

#include "model/scenario.hpp"

namespace crushbox {

struct KeyEntry {
    std::string path;      // dotted, "solver.time_step", "piles.0.width" (or "piles.N.width", see list_keys)
    std::string section;   // the mapping it is in: "" (top level), "solver", "piles.0", "piles.0.faces"
    KeyDoc doc;
    std::string value;     // as YAML writes it: 1.0e-04, "box2d" (bare), [0.1, 0.2], ""
};

struct SectionEntry {
    std::string path;      // "solver", "sample.generate", "piles.0"
    std::string meaning;
};

struct KeyList {
    std::vector<SectionEntry> sections;   // in file order, a section before the sections inside it
    std::vector<KeyEntry> keys;
};

// The keys of `scenario`, all three sample sources included. List items are numbered 0, 1, ...,
// or all named `item_label` when it is not empty ("piles.N.width", for the reference).
KeyList list_keys(const Scenario& scenario, const std::string& item_label = "");

// The keys of `scenario` whose value differs from the key's default (piles: from a default pile).
// The ignored-key warnings and the other-shape refusals look only at these, so that a resolved
// scenario (`crushbox check`, run.yaml: every key written, at its default) reads back quietly.
std::vector<KeyEntry> changed_keys(const Scenario& scenario);

// "both", "box2d" or "soft"
const char* method_name(Method m);

} // namespace crushbox

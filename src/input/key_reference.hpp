#pragma once
// The key reference of `crushbox keys` (docs/scenario-keys.md): every scenario key with its default,
// unit, the method that uses it and its meaning, one Markdown table per mapping, in file order.
#include <string>

namespace crushbox {

std::string key_reference_markdown();

} // namespace crushbox

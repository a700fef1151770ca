#pragma once
// series.csv as a study keeps it (docs/sweeps.md, "Studies"): the run's file with each decimal
// number (a field with a '.' or an exponent that reads whole as a double) written to
// study_series_digits significant digits in its shortest form, and every other field (pile names,
// counts, steps, empty fields) as it was. A drive's 1 mm rows are most of a study's bytes and their
// last digits are round-off (a force scatters by per cent from bed to bed); 9 digits keep every digit
// the tables and charts use, in about a quarter fewer bytes. Applying it twice gives the same text.
#include <string>

namespace crushbox {

inline constexpr int study_series_digits = 9;

std::string study_series_text(const std::string& csv);

} // namespace crushbox

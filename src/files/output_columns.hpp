#pragma once
// The output files of docs/output-files.md and their columns (CSV) or fields (summary.yaml), each with
// its unit: the one table that the CSV writers take their headers from and that
// `crushbox keys output` prints (docs/output-files.md).
#include <string>
#include <vector>

namespace crushbox {

struct OutputColumn {
    const char* name;
    const char* unit;      // "" when it has none
    const char* meaning;
};

struct OutputFile {
    const char* name;                    // "series.csv", "frames/NNNN.vtp"
    const char* meaning;
    std::vector<OutputColumn> columns;   // CSV columns in order, summary.yaml fields; empty for pictures
};

const std::vector<OutputFile>& output_files();

// the header of one CSV file of the table ("series.csv")
std::vector<std::string> csv_columns(const std::string& file);

// the reference as Markdown
std::string output_reference_markdown();

} // namespace crushbox

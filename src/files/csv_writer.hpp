#pragma once
// One CSV writer for every table of the output folder: a header, then rows flushed as written
// (a killed run keeps what it had, docs/output-files.md).
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include "files/atomic_file.hpp"
#include "model/number_format.hpp"
#include "model/text_join.hpp"

namespace crushbox {

class CsvWriter {
public:
    CsvWriter() = default;
    // append = true continues an existing file (resume) without writing the header again
    CsvWriter(const std::string& path, const std::vector<std::string>& columns, bool append = false)
        : path_(path), columns_(columns.size())
    {
        file_ = std::fopen(path.c_str(), append ? "a" : "w");
        if (!file_) fail();
        if (!append) {
            put(join_text(columns, ","));
        }
    }
    CsvWriter(const CsvWriter&) = delete;
    CsvWriter& operator=(const CsvWriter&) = delete;
    CsvWriter(CsvWriter&& o) noexcept : file_(o.file_), path_(std::move(o.path_)), columns_(o.columns_) { o.file_ = nullptr; }
    CsvWriter& operator=(CsvWriter&& o) noexcept
    {
        std::swap(file_, o.file_);
        std::swap(path_, o.path_);
        columns_ = o.columns_;
        return *this;
    }
    ~CsvWriter()
    {
        if (file_) std::fclose(file_);
    }

    // a cell is a number or a text; numbers take the shortest exact form
    struct Cell {
        std::string text;
        Cell(double v) : text(format_number(v)) {}
        Cell(int v) : text(std::to_string(v)) {}
        Cell(long v) : text(std::to_string(v)) {}
        Cell(long long v) : text(std::to_string(v)) {}
        Cell(unsigned long v) : text(std::to_string(v)) {}
        Cell(const std::string& v) : text(v) {}
        Cell(const char* v) : text(v) {}
    };

    void row(const std::vector<Cell>& cells)
    {
        if (cells.size() != columns_) throw std::logic_error("csv row with the wrong number of cells");
        put(join_text(cells, ",", [](const Cell& c) { return c.text; }));
    }

private:
    // one line, flushed; a failed write (a full disk) is an error, not a silent gap
    void put(const std::string& line)
    {
        if (std::fprintf(file_, "%s\n", line.c_str()) < 0 || std::fflush(file_) != 0) fail();
    }
    [[noreturn]] void fail() const { throw WriteError("cannot write " + path_ + ": " + std::strerror(errno)); }

    std::FILE* file_ = nullptr;
    std::string path_;
    std::size_t columns_ = 0;
};

} // namespace crushbox

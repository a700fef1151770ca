#pragma once
// runs.csv and beds.csv of a sweep folder: the resolved list of runs that the local workers, the Slurm
// task scripts and gather all read.
//
//   index,folder,bed,KEY,KEY,...
//   0,"piles.0.shape=flat,seed=1","beds/seed=1/bed.bed",flat,1
//
// index counts from 0 (the Slurm array task id); folder is relative to the sweep folder; bed is the
// bed file a drive reads (runs.csv) or a bed run writes (beds.csv), relative to the sweep folder, ""
// when none. folder and bed are always in double quotes (folder names hold commas); values never
// hold commas, quotes or spaces (the sweep file reader refuses them), so they are bare.
#include <string>
#include <vector>

#include "sweep/sweep_grid.hpp"

namespace crushbox {

struct TableRow {
    int index = 0;
    std::string folder;
    std::string bed;
    std::vector<std::string> values;
};

struct SweepTable {
    std::vector<std::string> keys;   // the columns after index,folder,bed
    std::vector<TableRow> rows;
};

SweepTable runs_table(const SweepPlan& plan, const SweepSpec& spec);
SweepTable beds_table(const SweepPlan& plan, const SweepSpec& spec);

std::string table_to_csv(const SweepTable& table);
// throws std::runtime_error naming the file and line when it is not such a table
SweepTable read_table(const std::string& path);

// one CSV line's cells (double quotes group, "" inside quotes is a quote)
std::vector<std::string> split_csv_line(const std::string& line);
// a cell for a CSV line: quoted when it holds a comma, a quote or a line break
std::string csv_cell(const std::string& text);

} // namespace crushbox

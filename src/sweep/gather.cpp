#include "sweep/gather.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>

#include "cairo/cairo_depth_chart.hpp"
#include "cairo/cairo_group_chart.hpp"
#include "files/atomic_file.hpp"
#include "model/input_error.hpp"
#include "model/number_format.hpp"
#include "model/text_join.hpp"
#include "sweep/axis_labels.hpp"
#include "sweep/depth_profiles.hpp"
#include "sweep/statistics.hpp"
#include "sweep/study.hpp"
#include "sweep/sweep_grid.hpp"
#include "sweep/sweep_run_state.hpp"
#include "sweep/sweep_table.hpp"
#include "yaml/yaml_summary.hpp"
#include "yaml/yaml_sweep.hpp"

namespace crushbox {

namespace fs = std::filesystem;

namespace {

struct RunRecord {
    const TableRow* row = nullptr;
    std::string exit_status;
    bool finished = false;
    std::map<std::string, double> figures;
};

struct Group {
    std::vector<std::string> values;   // of the group_by keys
    std::vector<const RunRecord*> runs;
    std::string label() const
    {
        const std::string s = join_text(values, ", ");
        return s.empty() ? "all runs" : s;
    }
};

std::string number_or_empty(double v) { return std::isfinite(v) ? format_number(v) : ""; }

// `name` is item N of a list (PREFIX.N, summary.yaml's lists flattened: yaml_summary.hpp) of which
// the run has item 0, so its list is only shorter
bool is_list_item_beyond(const std::string& name, const std::map<std::string, double>& figures)
{
    const std::size_t dot = name.rfind('.');
    if (dot == std::string::npos || dot + 1 == name.size()) return false;
    if (name.find_first_not_of("0123456789", dot + 1) != std::string::npos) return false;
    return figures.count(name.substr(0, dot) + ".0") > 0;
}

// 4 significant digits for the Markdown table
std::string short_number(double v)
{
    if (!std::isfinite(v)) return "–";
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.4g", v);
    return buffer;
}

Statistics figure_statistics(const Group& g, const std::string& figure)
{
    std::vector<double> values;
    for (const RunRecord* r : g.runs)
        if (r->finished)
            if (auto it = r->figures.find(figure); it != r->figures.end()) values.push_back(it->second);
    return statistics(values);
}

std::string markdown(const SweepSpec& spec, const std::vector<Group>& groups, const GatherResult& result)
{
    std::string s = "# Sweep " + spec.name + "\n\n" + std::to_string(result.runs) + " runs: " +
                    std::to_string(result.finished) + " finished, " + std::to_string(result.failed) + " failed, " +
                    std::to_string(result.runs - result.finished - result.failed) +
                    " not run. Each cell: mean ± standard error over the finished runs of the group (n runs).\n\n|";
    for (const std::string& k : spec.group_by) s += " " + k + " |";
    if (spec.group_by.empty()) s += " group |";
    s += " n |";
    for (const std::string& f : spec.figures) s += " " + f + " |";
    s += "\n|";
    for (std::size_t i = 0; i < std::max<std::size_t>(spec.group_by.size(), 1) + 1 + spec.figures.size(); ++i) s += "---|";
    s += "\n";
    for (const Group& g : groups) {
        s += "|";
        if (spec.group_by.empty()) s += " all runs |";
        for (const std::string& v : g.values) s += " " + v + " |";
        int finished = 0;
        for (const RunRecord* r : g.runs) finished += r->finished;
        s += " " + std::to_string(finished) + " |";
        for (const std::string& f : spec.figures) {
            const Statistics st = figure_statistics(g, f);
            s += " " + short_number(st.mean) + (std::isfinite(st.standard_error) ? " ± " + short_number(st.standard_error) : "") + " |";
        }
        s += "\n";
    }
    return s;
}

// depth_profiles.csv and charts/depth_<column>.png: each group's curves against depth over its beds
// (the csv at every series row, the charts each run's rows averaged over bins of chart_bin_m first)
void write_depth_profiles(const fs::path& root, const std::vector<Group>& groups, GatherResult& result)
{
    std::vector<DepthProfile> profiles;                                                  // every series row (the csv)
    std::vector<std::pair<std::string, std::vector<std::map<long long, std::vector<double>>>>> curves;   // label, runs' rows
    long long deepest = 0;
    for (const Group& g : groups) {
        // the piles in the order the runs drove them: the first under the group's label, each
        // further one (the paper's second pile) as "<label> / <pile name>"
        std::vector<std::string> names;
        std::vector<std::vector<PileRows>> runs;
        for (const RunRecord* r : g.runs) {
            if (!r->finished) continue;
            try {
                runs.push_back(pile_rows((root / r->row->folder / "series.csv").string()));
            } catch (const std::runtime_error& e) {
                result.warnings.push_back(e.what());
                continue;
            }
            for (const PileRows& p : runs.back())
                if (std::find(names.begin(), names.end(), p.pile) == names.end()) names.push_back(p.pile);
        }
        if (names.empty()) curves.push_back({g.label(), {}});   // every column, no depth
        for (std::size_t k = 0; k < names.size(); ++k) {
            curves.push_back({k == 0 ? g.label() : g.label() + " / " + names[k], {}});
            for (const std::vector<PileRows>& run : runs)
                for (const PileRows& p : run)
                    if (p.pile == names[k]) {
                        curves.back().second.push_back(p.rows);
                        if (!p.rows.empty()) deepest = std::max(deepest, p.rows.rbegin()->first);
                    }
        }
    }
    const double bin_m = chart_bin_m(deepest / depth_keys_per_m);
    std::vector<DepthProfile> charted;   // each run's rows in bins of bin_m (the charts)
    for (const auto& [label, runs] : curves) {
        profiles.push_back(depth_profile(label, runs));
        std::vector<std::map<long long, std::vector<double>>> binned;
        for (const auto& rows : runs) binned.push_back(binned_rows(rows, bin_m));
        charted.push_back(depth_profile(label, binned));
    }
    write_file_atomically((root / "depth_profiles.csv").string(), depth_profiles_csv(profiles));
    const std::map<std::string, std::pair<std::string, std::string>> labels = {
        {"tip_N", {"Tip resistance", "N/m"}}, {"outer_shaft_N", {"Outer shaft resistance", "N/m"}},
        {"total_N", {"Total resistance", "N/m"}}, {"particles", {"Number of particles", ""}}};
    char bin_text[32];
    std::snprintf(bin_text, sizeof bin_text, "%.2g mm", bin_m * 1000);   // "10 mm", "0.11 mm"
    for (const std::string& column : profile_columns) {
        const auto& [label, unit] = labels.at(column);
        DepthChart chart{label + " against depth: mean per " + std::string(bin_text) + ", band ± 2 standard errors", label, unit, {}};
        for (const DepthProfile& p : charted) {
            DepthBandLine line{p.group, p.depth_m, {}, {}, {}};
            for (const Statistics& st : p.at.at(column)) {
                const double half = std::isfinite(st.standard_error) ? 2 * st.standard_error : 0.0;
                line.mean.push_back(st.mean);
                line.low.push_back(st.mean - half);
                line.high.push_back(st.mean + half);
            }
            chart.lines.push_back(line);
        }
        draw_depth_chart(chart, (root / "charts" / ("depth_" + column + ".png")).string());
    }
}

} // namespace

GatherResult gather(const std::string& dir)
{
    const fs::path root(dir);
    if (!fs::exists(root / "sweep.yaml") || !fs::exists(root / "runs.csv"))
        throw InputError(Problem{dir, 0, 0, "", "not a sweep folder (no sweep.yaml and runs.csv: the output folder of crushbox sweep)"});
    SourceMap where;
    const SweepSpec spec = load_sweep((root / "sweep.yaml").string(), where);
    SweepTable table;
    try {
        table = read_table((root / "runs.csv").string());
    } catch (const std::runtime_error& e) {
        throw InputError(Problem{(root / "runs.csv").string(), 0, 0, "", e.what()});
    }

    // each run: its exit status and, when it finished, its figures; the columns in order of first appearance
    GatherResult result;
    std::vector<RunRecord> records;
    std::vector<std::string> figure_names;
    for (const TableRow& row : table.rows) {
        RunRecord r;
        r.row = &row;
        const std::string run_dir = (root / row.folder).string();
        r.exit_status = read_exit_status(run_dir);
        r.finished = fs::exists(root / row.folder / "summary.yaml") && run_state(run_dir) == RunState::finished;
        if (r.finished)
            for (const auto& [name, value] : read_summary_figures((root / row.folder / "summary.yaml").string())) {
                if (!r.figures.count(name) && std::find(figure_names.begin(), figure_names.end(), name) == figure_names.end())
                    figure_names.push_back(name);
                r.figures[name] = value;
            }
        result.runs++;
        result.finished += r.finished;
        result.failed += !r.finished && !r.exit_status.empty();
        records.push_back(std::move(r));
    }

    // a list's item beyond a finished run's list (generation_counts.4 of a run whose fragments reached
    // generation 3) is 0 discs, not a missing figure: counted as 0 in its group's statistics
    for (RunRecord& r : records) {
        if (!r.finished) continue;
        for (const std::string& f : figure_names)
            if (!r.figures.count(f) && is_list_item_beyond(f, r.figures)) r.figures[f] = 0;
    }

    // sweep.csv
    std::string csv = "index,folder";
    for (const std::string& k : table.keys) csv += "," + k;
    csv += ",exit_status";
    for (const std::string& f : figure_names) csv += "," + csv_cell(f);
    csv += "\n";
    for (const RunRecord& r : records) {
        csv += std::to_string(r.row->index) + "," + csv_cell(r.row->folder);
        for (const std::string& v : r.row->values) csv += "," + v;
        csv += "," + r.exit_status;
        for (const std::string& f : figure_names) {
            auto it = r.figures.find(f);
            csv += "," + (it == r.figures.end() ? std::string() : format_number(it->second));
        }
        csv += "\n";
    }
    write_file_atomically((root / "sweep.csv").string(), csv);

    // the groups, in order of first appearance
    std::vector<std::size_t> group_columns;
    for (const std::string& k : spec.group_by) {
        const auto it = std::find(table.keys.begin(), table.keys.end(), k);
        if (it == table.keys.end())
            throw InputError(Problem{(root / "runs.csv").string(), 1, 0, "group_by", "'" + k + "' is not a column of runs.csv"});
        group_columns.push_back(std::size_t(it - table.keys.begin()));
    }
    std::vector<Group> groups;
    for (const RunRecord& r : records) {
        std::vector<std::string> values;
        for (std::size_t c : group_columns) values.push_back(r.row->values[c]);
        auto g = std::find_if(groups.begin(), groups.end(), [&](const Group& x) { return x.values == values; });
        if (g == groups.end()) g = groups.insert(groups.end(), Group{values, {}});
        g->runs.push_back(&r);
    }

    // groups.csv: figure by figure, group by group
    std::string gcsv;
    for (const std::string& k : spec.group_by) gcsv += k + ",";
    gcsv += "figure,count,mean,std,stderr\n";
    for (const std::string& f : figure_names)
        for (const Group& g : groups) {
            const Statistics st = figure_statistics(g, f);
            for (const std::string& v : g.values) gcsv += v + ",";
            gcsv += csv_cell(f) + "," + std::to_string(st.count) + "," + number_or_empty(st.mean) + "," +
                    number_or_empty(st.std) + "," + number_or_empty(st.standard_error) + "\n";
        }
    write_file_atomically((root / "groups.csv").string(), gcsv);

    // the charts of the named figures
    fs::create_directories(root / "charts");
    const std::string x_label = join_text(spec.group_by, ", ", key_axis_label);
    for (const std::string& f : spec.figures) {
        // a figure no finished run has (a pile no run drives, say); before any run has finished, every one is so
        if (result.finished > 0 && std::find(figure_names.begin(), figure_names.end(), f) == figure_names.end())
            result.warnings.push_back(dir + "/sweep.yaml: figures: '" + f + "' is in no finished run's summary.yaml");
        GroupChart chart{f + ": mean ± 2 standard errors", figure_axis_label(f), x_label.empty() ? "all runs" : x_label, {}};
        for (const Group& g : groups) {
            const Statistics st = figure_statistics(g, f);
            chart.groups.push_back(GroupPoint{g.label(), st.mean, st.standard_error, st.count});
        }
        draw_group_chart(chart, (root / "charts" / (encode_folder_part(f) + ".png")).string());
    }

    write_file_atomically((root / "sweep.md").string(), markdown(spec, groups, result));
    write_depth_profiles(root, groups, result);

    // a sweep that feeds a study: its finished runs added there, and the study's tables gathered anew
    if (!spec.study.empty()) {
        result.added_to_study = add_to_study(spec.study, spec, table, dir, result.warnings);
        if (!fs::exists(fs::path(spec.study) / "runs.csv")) return result;   // no finished run yet
        const GatherResult study = gather(spec.study);
        result.warnings.insert(result.warnings.end(), study.warnings.begin(), study.warnings.end());
        result.study_finished = study.finished;
        result.study_runs = study.runs;
    }
    return result;
}

} // namespace crushbox

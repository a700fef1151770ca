// The paper study in the repository (studies/paper/, docs/sweeps.md "Studies"): `crushbox gather`
// on each committed study, in a copy, writes the tables the study holds, byte for byte, and
// docs/reproduction.md shows each study's sweep.md as it is (tools/study_tables.sh puts it there).
#include <doctest/doctest.h>

#include <unistd.h>

#include <sstream>

#include "run_binary.hpp"

using namespace scenario_test;
namespace fs = std::filesystem;

TEST_CASE("study tables: gather on each committed study rebuilds its tables, and docs/reproduction.md shows them")
{
    const std::string doc = read_text(source("docs/reproduction.md"));
    int studies = 0;
    for (const auto& entry : fs::directory_iterator(source("studies/paper"))) {
        if (!entry.is_directory() || !fs::exists(entry.path() / "runs.csv")) continue;
        const std::string name = entry.path().filename().string();
        CAPTURE(name);
        const std::string copy = fresh_dir("study_tables_" + name + "_" + std::to_string(getpid()));
        fs::copy(entry.path(), copy, fs::copy_options::recursive);
        fs::remove(copy + "/sweep.md");
        fs::remove(copy + "/groups.csv");
        const Result r = run_crushbox("gather " + copy + " --quiet");
        INFO(r.output);
        REQUIRE(r.status == 0);
        const std::string table = read_text(copy + "/sweep.md");
        CHECK(table == read_text(entry.path().string() + "/sweep.md"));
        CHECK(read_text(copy + "/groups.csv") == read_text(entry.path().string() + "/groups.csv"));
        CHECK(doc.find("<!-- study " + name + " -->\n" + table + "<!-- end of study " + name + " -->\n") != std::string::npos);
        ++studies;
    }
    // none yet is not a failure of the tables, but say so in the test's output
    if (studies == 0) std::printf("study tables: no study in studies/paper has runs yet\n");
}

namespace {

std::string paper_tables(const std::string& studies)
{
    const Result r = run_command("python3 " + source("tools/paper_tables.py") + " " + studies);
    INFO(r.output);
    REQUIRE(r.status == 0);
    return r.output;
}

} // namespace

// tests/scenario/files/paper_study: two beds per shape and two second-pile runs, numbers made by hand;
// the third flat run failed (exit status 3) and must not count.
TEST_CASE("paper tables: means, bed-to-bed standard errors and the claims' verdicts of a hand-made study")
{
    const std::string t = paper_tables(source("tests/scenario/files/paper_study"));
    CAPTURE(t);
    // flat totals 100 and 110 kN/m: mean 105, sample std 7.07, se 7.07 / sqrt(2) = 5.0; 105 / 52.5 = 2.00
    CHECK(t.find("| flat | soft, 0.5 m/s | 2 | 92.5 ± 2.5 (45) | 12.5 ± 2.5 (7.5) | 0.0 ± 0.0 (-) | 105.0 ± 5.0 (52.5) | 2.00 | 5,100 ± 100 |") != std::string::npos);
    // claims bed by bed: flat - open = 100 - 60 and 110 - 66 = 40 and 44 kN/m, mean 42, sample std 2.83,
    // se 2.0: +21.0 se
    CHECK(t.find("| total resistance: flat > open | not run | holds (+21.0 se, n = 2) | not run |") != std::string::npos);
    // open - triangular = 60 - 64 and 66 - 76 = -4 and -10, mean -7, se 3.0: -2.3 se (the groups' means
    // 63 +- 3 and 70 +- 6 in quadrature would give -7 / 6.7 = -1.0: the beds' shared spread counted twice)
    CHECK(t.find("| total resistance: open > triangular | not run | reversed (-2.3 se, n = 2) |") != std::string::npos);
    // crushes open - triangular = 1,800 - 4,000 and 1,600 - 4,400 = -2,200 and -2,800, mean -2,500, se 300: -8.3 se
    CHECK(t.find("| crushing: open > triangular | not run | reversed (-8.3 se, n = 2) |") != std::string::npos);
    // the shapes' ratios bed by bed, as geometric means: flat / open = 100 / 60 and 110 / 66, both 5 / 3,
    // no spread; open / triangular = 60 / 64 and 66 / 76, sqrt(0.9375 x 0.8684) = 0.902; crushes flat /
    // open = 5,000 / 1,800 and 5,200 / 1,600, sqrt(2.778 x 3.25) = 3.005; two beds: no range, no verdict
    CHECK(t.find("| total resistance: flat / open | 1.42 | not run | 1.67 (n = 2, no spread) | not run |") != std::string::npos);
    CHECK(t.find("| total resistance: open / triangular | 1.06 | not run | 0.90 (n = 2) | not run |") != std::string::npos);
    CHECK(t.find("| crushes: flat / open | - | not run | 3.00 (n = 2) | not run |") != std::string::npos);
    // second pile, bed by bed: tip 70 - 40 and 90 - 50 kN/m, mean 35, se 5: +7.0 se
    CHECK(t.find("| second pile's tip resistance above the first's | not run | holds (+7.0 se, n = 2) |") != std::string::npos);
    // crushes 1,900 - 2,000 and 1,950 - 2,100: mean -125, se 25: -5.0 se
    CHECK(t.find("| second pile crushes more than the first | not run | reversed (-5.0 se, n = 2) |") != std::string::npos);
    // tip ratios 1.7 and 1.9: 1.80 +- 0.10, 1.80 / 1.78 = 1.01; driven 50 and 54 cm: 52.0 +- 2.0, 52 / 52.4 = 0.99
    CHECK(t.find("| soft, 0.5 m/s | 2 | 1.80 ± 0.10 (x1.01 of the paper) | 1.00 ± 0.10 (x0.30 of the paper) | 1.63 ± 0.05 | "
                 "52.0 ± 2.0 (x0.99 of the paper) |") != std::string::npos);
    // each bed's runs as the hand-made sweep.csv files give them: bed 2's totals 110, 66, 76 kN/m with
    // 5,200, 1,600, 4,400 crushes, its drives all 100 s, the second pile's run 60 and 101 kN/m, 54 cm, 200 s
    CHECK(t.find("| soft, 0.5 m/s | 2 | 110.0 (5,200) | 66.0 (1,600) | 76.0 (4,400) | 100 | 60.0 (2,100) | 101.0 (1,950) | "
                 "54.0 | 200 |") != std::string::npos);
    // one bed has no standard error: the claim is not resolved, with the difference
    const std::string one = fresh_dir("paper_tables_one_bed_" + std::to_string(getpid()));
    fs::create_directories(one + "/shapes_soft");
    const std::string two = read_text(source("tests/scenario/files/paper_study/shapes_soft/sweep.csv"));
    write_file(one + "/shapes_soft/sweep.csv", two.substr(0, two.find("\n3,") + 1));
    const std::string t1 = paper_tables(one);
    CAPTURE(t1);
    CHECK(t1.find("| total resistance: flat > open | not run | not resolved (1 bed: +40.0 kN/m) | not run |") != std::string::npos);
    CHECK(t1.find("| total resistance: flat / open | 1.42 | not run | 1.67 (1 bed) | not run |") != std::string::npos);
    // each method's column and rows from its own folders: the quasi-static study from shapes_quasi_static
    fs::create_directories(one + "/shapes_quasi_static");
    write_file(one + "/shapes_quasi_static/sweep.csv", two);
    const std::string t2 = paper_tables(one);
    CAPTURE(t2);
    CHECK(t2.find("| flat | soft, quasi-static | 2 | 92.5 ± 2.5 (45) |") != std::string::npos);
    CHECK(t2.find("| total resistance: flat > open | holds (+21.0 se, n = 2) | not resolved (1 bed: +40.0 kN/m) | not run |") !=
          std::string::npos);
    // an unresolved claim's beds to resolve it: flat - open = 10, -2 and 4 kN/m over three beds, mean 4,
    // sample std 6, se 6 / sqrt(3) = 3.46: +1.15 se; 3 (2 / 1.15)^2 = 4 std^2 / mean^2 = 4 * 36 / 16 = 9 beds
    write_file(one + "/shapes_quasi_static/sweep.csv",
               "index,folder,seed,piles.0.shape,exit_status,final_total_N\n"
               "0,f1,1,flat,0,30000\n1,o1,1,open,0,20000\n2,f2,2,flat,0,20000\n"
               "3,o2,2,open,0,22000\n4,f3,3,flat,0,25000\n5,o3,3,open,0,21000\n");
    const std::string t4 = paper_tables(one);
    CAPTURE(t4);
    CHECK(t4.find("| total resistance: flat > open | not resolved (+1.2 se, n = 3; about 9 beds would resolve it if mean and "
                  "spread held) |") != std::string::npos);
    // its ratio bed by bed: flat / open = 1.5, 0.9091 and 1.1905, logarithms 0.4055, -0.0953 and 0.1744,
    // mean 0.1615, sample std 0.2506, se 0.1447: exp(0.1615) = 1.18, two se exp(0.1615 -+ 0.2894) = 0.88 to
    // 1.57; the paper's ln(52.5 / 37) = 0.3500 at (0.1615 - 0.3500) / 0.1447 = -1.3 se: inside. No crushes
    // in that sweep.csv: "-" (the 0.5 m/s column: its one bed, 5,000 / 1,800)
    CHECK(t4.find("| total resistance: flat / open | 1.42 | 1.18 (0.88 to 1.57 at two se, n = 3): the paper's inside (-1.3 se) |") !=
          std::string::npos);
    CHECK(t4.find("| crushes: flat / open | - | - | 2.78 (1 bed) | not run |") != std::string::npos);
    // flat / triangular = 30 / 10, 32 / 10 and 28 / 10 kN/m: logarithms 1.0986, 1.1632, 1.0296, mean 1.0971,
    // se 0.0386: 3.00, 2.77 to 3.24; the paper's ln 1.5 = 0.4055 at (1.0971 - 0.4055) / 0.0386 = +17.9 se:
    // outside. Crushes flat / open 100 / 50, 200 / 0 and 300 / 100: bed 2's zero has no ratio, left out
    // and said so; sqrt(2 x 3) = 2.45
    write_file(one + "/shapes_quasi_static/sweep.csv",
               "index,folder,seed,piles.0.shape,exit_status,final_total_N,crushed\n"
               "0,f1,1,flat,0,30000,100\n1,o1,1,open,0,20000,50\n2,t1,1,triangular,0,10000,10\n"
               "3,f2,2,flat,0,32000,200\n4,o2,2,open,0,21000,0\n5,t2,2,triangular,0,10000,10\n"
               "6,f3,3,flat,0,28000,300\n7,o3,3,open,0,22000,100\n8,t3,3,triangular,0,10000,10\n");
    const std::string t5 = paper_tables(one);
    CAPTURE(t5);
    CHECK(t5.find("| total resistance: flat / triangular | 1.50 | 3.00 (2.77 to 3.24 at two se, n = 3): the paper's outside (+17.9 se) |") !=
          std::string::npos);
    CHECK(t5.find("| crushes: flat / open | - | 2.45 (n = 2; 1 bed with a zero left out) |") != std::string::npos);
    // that sweep.csv has no other figure: those cells say "-"; flat 25 +- 2.9 kN/m (std 5 / sqrt(3)), 25 / 52.5 = 0.48
    CHECK(t4.find("| flat | soft, quasi-static | 3 | - | - | - | 25.0 ± 2.9 (52.5) | 0.48 | - | - (5) | - | - |") !=
          std::string::npos);
    // and the 0.5 m/s drive over it (this folder's one 0.5 m/s bed: flat 100 kN/m over 30): 3.33; its other
    // ratios "-"
    CHECK(t4.find("| flat | 1 | 3.33 | - | - | - |") != std::string::npos);
    // no mean difference at all (the second pile's shaft, 9 - 10 and 11 - 10 kN/m): no number of beds
    CHECK(t.find("| second pile's shaft resistance above the first's | not run | not resolved (+0.0 se, n = 2) | not run |") !=
          std::string::npos);

    // the 0.5 m/s drive over the quasi-static one, bed by bed: the hand-made quasi-static flat totals
    // 25 and 22 kN/m against 100 and 110 give ratios 4 and 5 (4.50 ± 0.50), tips 18 and 19 against 90
    // and 95 give 5 and 5, crushes 500 and 260 against 5,000 and 5,200 give 10 and 20 (15.00 ± 5.00);
    // the open pile only on seed 1 (60 over 30); no triangular bed with both
    const std::string slow = fresh_dir("paper_tables_rate_" + std::to_string(getpid()));
    fs::copy(source("tests/scenario/files/paper_study"), slow, fs::copy_options::recursive);
    fs::create_directories(slow + "/shapes_quasi_static");
    write_file(slow + "/shapes_quasi_static/sweep.csv",
               "index,folder,seed,piles.0.shape,exit_status,final_tip_N,final_outer_shaft_N,final_inner_shaft_N,final_total_N,crushed\n"
               "0,\"seed=1,piles.0.shape=flat\",1,flat,0,18000,7000,0,25000,500\n"
               "1,\"seed=1,piles.0.shape=open\",1,open,0,10000,10000,10000,30000,900\n"
               "2,\"seed=2,piles.0.shape=flat\",2,flat,0,19000,3000,0,22000,260\n");
    const std::string t3 = paper_tables(slow);
    CAPTURE(t3);
    CHECK(t3.find("| flat | 2 | 4.50 ± 0.50 | 5.00 ± 0.00 |") != std::string::npos);
    // a bed with some shapes only, and a sweep.csv without wall_s: their cells are empty
    CHECK(t3.find("| soft, quasi-static | 2 | 22.0 (260) |  |  |  |  |  |  |  |\n") != std::string::npos);
    CHECK(t3.find(" | 15.00 ± 5.00 |\n| open | 1 | 2.00 | 2.00 | 2.00 | 2.00 |\n| triangular | 0 | no bed with both |") !=
          std::string::npos);
    CHECK(t1.find("| second pile: second | soft, 0.5 m/s | 0 | not run |") != std::string::npos);
}

// on a copy of the committed study, gathered afresh: the study commits its runs and tables but not
// what gather derives besides (depth_profiles.csv, the charts the page does not show: its .gitignore)
TEST_CASE("paper tables: docs/reproduction.md shows the comparison of the committed studies, gathered again")
{
    const std::string doc = read_text(source("docs/reproduction.md"));
    const std::string copy = fresh_dir("paper_tables_committed_" + std::to_string(getpid())) + "/paper";
    fs::create_directories(copy);
    fs::copy(source("studies/paper"), copy, fs::copy_options::recursive);
    for (const auto& entry : fs::directory_iterator(copy)) {
        if (!entry.is_directory() || !fs::exists(entry.path() / "runs.csv")) continue;
        fs::remove(entry.path() / "depth_profiles.csv");
        fs::remove_all(entry.path() / "charts");
        const Result r = run_crushbox("gather " + entry.path().string() + " --quiet");
        INFO(r.output);
        REQUIRE(r.status == 0);
    }
    const std::string t = paper_tables(copy);
    CHECK(doc.find("<!-- paper tables -->\n" + t + "<!-- end of paper tables -->\n") != std::string::npos);
}

namespace {

// a series.csv's rows of its first pile, without the pile's name and wall_s
std::vector<std::string> first_pile_rows(const Table& t)
{
    const std::size_t pile = t.col("pile"), wall = t.col("wall_s");
    std::vector<std::string> rows;
    for (const auto& row : t.rows) {
        if (row.at(pile) != t.rows.front().at(pile)) break;
        std::string s;
        for (std::size_t i = 0; i < row.size(); ++i)
            if (i != pile && i != wall) s += row[i] + ",";
        rows.push_back(s);
    }
    return rows;
}

// the lines of summary.yaml's first pile, from its "  - name:" to the next pile's, without "held: true"
std::string first_pile_summary(const fs::path& summary)
{
    std::istringstream in(read_text(summary.string()));
    std::string block;
    int piles = 0;
    for (std::string line; std::getline(in, line);) {
        if (line.rfind("  - name:", 0) == 0) ++piles;
        if (piles > 1 || (piles == 1 && line.rfind("  ", 0) != 0)) break;
        if (piles == 1 && line != "    held: true") block += line + "\n";
    }
    return block;
}

} // namespace

// docs/reproduction.md compares the second pile with its run's own first pile, and says that first
// pile is the shapes study's flat drive into the same bed: the same rows, bed by bed, in the study
// (for a run that goes on from that drive's final.bed, the same figures in summary.yaml).
TEST_CASE("study: each second-pile run's first pile is its method's flat drive into the same bed, row for row")
{
    int compared = 0;
    for (const std::string method : {"quasi_static", "soft", "box2d"}) {
        const fs::path shapes = source("studies/paper/shapes_" + method), second = source("studies/paper/second_pile_" + method);
        if (!fs::exists(second)) continue;
        for (const auto& entry : fs::directory_iterator(second)) {
            const std::string name = entry.path().filename().string();   // seed=N
            const fs::path flat = shapes / (name + ",piles.0.shape=flat") / "series.csv";
            if (name.rfind("seed=", 0) != 0 || !fs::exists(entry.path() / "series.csv") || !fs::exists(flat)) continue;
            CAPTURE(entry.path().string());
            const Table flat_rows = read_csv(flat.string()), rows = read_csv((entry.path() / "series.csv").string());
            const std::vector<std::string> a = first_pile_rows(flat_rows);
            CHECK(a.size() > 100);   // a 45 cm drive's 1 mm rows
            if (rows.rows.front().at(rows.col("pile")) == "second") {
                // a run going on from the flat drive's final.bed (box2d's): its rows are the second
                // pile's, from the step after the flat drive's last, and its summary's first pile is
                // the flat drive's, figure for figure (held, as the final.bed carried it)
                CHECK(rows.num(0, "step") > flat_rows.num(flat_rows.size() - 1, "step"));
                CHECK(first_pile_summary(entry.path() / "summary.yaml") == first_pile_summary(flat.parent_path() / "summary.yaml"));
            } else {
                CHECK(a == first_pile_rows(rows));
            }
            ++compared;
        }
    }
    std::printf("study: %d beds with both the flat drive and the second pile\n", compared);
}

// The study's files in git (a clone's studies/paper) stay under 10 MB; at its full grid (84 drives of
// about 55 kB and 20 second-pile runs of about 120 kB, the tables besides) about 8 MB
// (studies/paper/README.md). A run parked mid-way (parked.tar.xz: its checkpoint and bed, tools/park.sh)
// is there only until it finishes, so it is counted apart: each archive under 4 MB (a box2d second
// pile with the flat drive's final.bed it goes on from, about 2 MB).
TEST_CASE("study tables: the committed study is under 10 MB, each parked run under 4 MB")
{
    const Result r = run_command("cd " + source("") + " && git ls-files -z studies/paper 2>/dev/null | xargs -0 -r du -b");
    long long results = 0;
    int files = 0;
    std::stringstream in(r.output);
    for (std::string line; std::getline(in, line);) {
        const auto tab = line.find('\t');
        if (tab == std::string::npos) continue;
        const long long bytes = std::atoll(line.c_str());
        const std::string path = line.substr(tab + 1);
        CAPTURE(path);
        ++files;
        if (path.size() >= 14 && path.compare(path.size() - 14, 14, "/parked.tar.xz") == 0) CHECK(bytes < 4'000'000);
        else results += bytes;
    }
    if (r.status != 0 || files == 0) {
        std::printf("study size: not a git checkout, not checked\n");
        return;
    }
    CAPTURE(results);
    CHECK(results < 10'000'000);
}

// find_bed_maker (src/input/bed_maker.hpp): the scenario whose preparation.save_bed makes a missing
// bed, found beside the scenario that reads it or in the folder above, as the shipped scenarios lie
// (scenarios/soft/flat_tip.yaml reads ../beds/paper_soft.bed, which scenarios/paper_bed_soft.yaml makes).
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>

#include "input/bed_maker.hpp"
#include "test_support.hpp"
#include "yaml/yaml_scenario.hpp"

namespace {

void write(const std::filesystem::path& path, const std::string& text)
{
    std::filesystem::create_directories(path.parent_path());
    std::ofstream(path) << text;
}

// the maker found as check_scenario finds it, reading each file's save_bed with the YAML adapter
std::string maker(const std::string& bed, const std::string& folder, const std::string& reader = "")
{
    return crushbox::find_bed_maker(bed, folder, reader, crushbox::saved_bed_of);
}

} // namespace

// the same file, symbolic links and all: `found` names `expected`
static bool names(const std::string& found, const std::filesystem::path& expected)
{
    std::error_code ec;
    return !found.empty() && std::filesystem::equivalent(found, expected, ec);
}

TEST_CASE("a missing bed's maker is the scenario whose save_bed names it, beside or above the reader")
{
    test_support::TempDir dir;
    const auto root = dir.path;
    // the folder above: another bed flow style and quoted, a save_bed in a comment, one in a file
    // that is not a scenario (sorted first, so that only the .yaml filter passes it over)
    write(root / "a_notes.txt", "save_bed: beds/soft.bed\n");
    write(root / "a_other.yaml", "preparation: {settle: {max_time: 1}, save_bed: \"beds/other.bed\"}\n");
    write(root / "b_commented.yaml", "# preparation:\n#   save_bed: beds/soft.bed\nname: x  # save_bed: beds/soft.bed\n");
    // save_bed as text of a block scalar, and under another mapping than preparation: neither saves a bed
    write(root / "b_notes.yaml", "notes: |\n  preparation:\n    save_bed: beds/soft.bed\nother: {save_bed: beds/soft.bed}\n");
    // a file that is not YAML (an unclosed flow mapping) is passed over
    write(root / "b_broken.yaml", "preparation: {save_bed: beds/soft.bed\n");
    write(root / "c_soft_bed.yaml", "name: soft_bed\npreparation:\n  save_bed: beds/soft.bed   # made here\n");
    // a `#` inside a plain value is not a comment; CRLF line ends and a tab after the colon
    write(root / "d_hash.yaml", "preparation:\r\n  save_bed:\tbeds/b#1.bed\r\n");
    // beside the reader: one that makes a bed in the folder above with a path through ..
    write(root / "sub" / "flow.yaml", "preparation: {save_bed: '../beds/flow.bed', settle: {max_time: 1}}\n");
    write(root / "sub" / "reader.yaml", "sample: {bed: ../beds/soft.bed}\n");

    const std::string sub = (root / "sub").string();
    CHECK(names(maker((root / "sub" / ".." / "beds" / "soft.bed").string(), sub), root / "c_soft_bed.yaml"));
    CHECK(names(maker((root / "beds" / "other.bed").string(), sub), root / "a_other.yaml"));
    CHECK(names(maker((root / "beds" / "flow.bed").string(), sub), root / "sub" / "flow.yaml"));
    CHECK(names(maker((root / "beds" / "b#1.bed").string(), sub), root / "d_hash.yaml"));
    // no scenario makes it, or it is made only two folders up: none named
    CHECK(maker((root / "beds" / "never.bed").string(), sub) == "");
    CHECK(maker((root / "beds" / "soft.bed").string(), (root / "sub" / "deeper").string()) == "");
}

TEST_CASE("a scenario that reads the bed it would save is not its own maker")
{
    test_support::TempDir dir;
    write(dir.path / "self.yaml", "sample: {bed: beds/s.bed}\npreparation: {save_bed: beds/s.bed}\n");
    const std::string bed = (dir.path / "beds" / "s.bed").string();
    CHECK(names(maker(bed, dir.path.string()), dir.path / "self.yaml"));
    CHECK(maker(bed, dir.path.string(), (dir.path / "self.yaml").string()) == "");
}

TEST_CASE("a bed maker under the working directory is named relative to it")
{
    test_support::TempDir dir;
    std::ofstream((dir.path / "bed.yaml").string()) << "preparation: {save_bed: beds/b.bed}\n";
    const auto here = std::filesystem::current_path();
    std::filesystem::current_path(dir.path);
    const std::string found = maker("beds/b.bed", "");
    std::filesystem::current_path(here);
    CHECK(found == "bed.yaml");
}

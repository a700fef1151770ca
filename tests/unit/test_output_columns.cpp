#include <doctest/doctest.h>

#include <set>
#include <stdexcept>

#include "files/output_columns.hpp"

using namespace crushbox;

TEST_CASE("output columns: docs/output-files.md's headers, every force N/m, no column twice")
{
    CHECK(csv_columns("series.csv") ==
          std::vector<std::string>{"pile", "step", "time_s", "depth_m", "tip_elevation_m", "tip_N", "outer_shaft_N",
                                   "inner_shaft_N", "total_N", "particles", "crushed", "max_generation", "wall_s",
                                   "speed_m_s", "deep_overlaps", "kinetic_J"});
    CHECK(csv_columns("particles_final.csv").size() == 10);
    CHECK_THROWS_AS(csv_columns("nothing.csv"), std::logic_error);
    for (const OutputFile& f : output_files()) {
        std::set<std::string> names;
        for (const OutputColumn& c : f.columns) {
            CAPTURE(c.name);
            CHECK(names.insert(c.name).second);
            const std::string name = c.name;
            // a name ending in _N is a force per metre of thickness
            if (name.size() > 2 && name.compare(name.size() - 2, 2, "_N") == 0) CHECK(std::string(c.unit) == "N/m");
        }
    }
    CHECK(output_reference_markdown().find("| `kinetic_J` | J/m |") != std::string::npos);
}

// src/sweep/axis_labels.hpp: gather's chart axes carry the unit of the figure or key they show.
#include "sweep/axis_labels.hpp"

#include <doctest/doctest.h>

using crushbox::figure_axis_label;
using crushbox::key_axis_label;

TEST_CASE("axis labels: a figure or swept key gets its unit from the output table and the key reference")
{
    // units as docs/output-files.md lists summary.yaml's fields (forces per metre of thickness)
    CHECK(figure_axis_label("final_total_N") == "final_total_N (N/m)");
    CHECK(figure_axis_label("second.final_tip_N") == "second.final_tip_N (N/m)");   // a further pile's
    CHECK(figure_axis_label("profile_s.solve") == "profile_s.solve (s)");         // a mapping's item
    CHECK(figure_axis_label("ground_heave_m") == "ground_heave_m (m)");
    CHECK(figure_axis_label("fines_kg") == "fines_kg (kg)");
    CHECK(figure_axis_label("crushed") == "crushed");                             // a count: no unit
    CHECK(figure_axis_label("generation_counts.2") == "generation_counts.2");
    CHECK(figure_axis_label("run.steps") == "run.steps");
    // units as docs/scenario-keys.md lists the keys
    CHECK(key_axis_label("piles.0.speed") == "piles.0.speed (m/s)");
    CHECK(key_axis_label("piles.12.width") == "piles.12.width (m)");
    CHECK(key_axis_label("breakage.strength_at_1mm") == "breakage.strength_at_1mm (Pa)");
    CHECK(key_axis_label("seed") == "seed");
    CHECK(key_axis_label("piles.0.shape") == "piles.0.shape");
    CHECK(key_axis_label("no.such.key") == "no.such.key");
}

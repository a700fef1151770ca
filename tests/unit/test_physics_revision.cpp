// The bed revision (model/physics_revision.hpp): a bed made at any revision from bed_revision to this
// build's counts as a bed of bed_revision; an older bed, or a newer build's, keeps its own number,
// so that sweeps and studies (sweep/run_settings.hpp) keep the first and make the others again.
#include <doctest/doctest.h>

#include "model/physics_revision.hpp"

using namespace crushbox;

TEST_CASE("physics revision: beds from the bed revision to this build's are one bed model, others are not")
{
    REQUIRE(bed_revision >= 1);
    REQUIRE(bed_revision <= physics_revision);
    for (int made = bed_revision; made <= physics_revision; ++made) {
        CAPTURE(made);
        CHECK(bed_revision_of(made) == bed_revision);
    }
    CHECK(bed_revision_of(bed_revision - 1) == bed_revision - 1);   // before the beds' last change
    CHECK(bed_revision_of(0) == 0);                                 // a run.yaml that named none
    CHECK(bed_revision_of(physics_revision + 1) == physics_revision + 1);   // a newer build's
}

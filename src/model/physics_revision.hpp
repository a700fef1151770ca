#pragma once
// The revision of crushbox's physics: raised by one with every change to the model that moves a
// run's numbers while its scenario keys stay the same (a new rule in the breakage pass, a changed
// contact law, another integration scheme). run.yaml names it, and a study takes a run made before
// only at the same revision and the same resolved scenario (docs/sweeps.md, "Studies"), so that
// runs of different models do not mix. A change of round-off alone (the same sums in another order)
// leaves it: in a drive through crushing grains round-off grows within millimetres to the scatter
// a micrometre's shift of the pile gives (docs/speed-accuracy.md), so two builds' runs are samples
// of one model, not the same files; run.yaml names the build too.
//   1: a fragment that would lie wholly inside a pile goes to the fines (docs/breakage.md)
//   2: a pile's ground (its start, depth and heave) counts only discs touching another disc or the
//      floor, not grains in flight (docs/limitations.md)

#include <cstdlib>
#include <sstream>
#include <string>

namespace crushbox {

constexpr int physics_revision = 2;

// the last revision that moved a bed's preparation (settling, compaction and their breakage): a bed
// made at this revision or a later one is this build's bed, so that a sweep keeps it and makes only
// the drives into it again. Revision 2 changed the piles alone.
constexpr int bed_revision = 1;

// the revision `made` as a bed's: bed_revision for any revision from bed_revision to this build's,
// otherwise `made` itself (an older bed, or a newer build's, which this build cannot vouch for)
constexpr int bed_revision_of(int made) { return made >= bed_revision && made <= physics_revision ? bed_revision : made; }

// the comment line of run.yaml that names it: this prefix, then the number
constexpr const char* physics_revision_prefix = "# physics revision ";

// the revision a run.yaml's text names on that line; 0 where it names none (run.yaml before revisions)
inline int physics_revision_named(const std::string& run_yaml)
{
    const std::string prefix = physics_revision_prefix;
    std::istringstream in(run_yaml);
    for (std::string line; std::getline(in, line);)
        if (line.rfind(prefix, 0) == 0) return std::atoi(line.c_str() + prefix.size());
    return 0;
}

} // namespace crushbox

#pragma once
// The words a scenario's choice keys allow, each an enum with its words (model/choice.hpp), and the
// preparation stage a checkpoint records. docs/scenario-keys.md lists them with their meaning.
#include <array>
#include <utility>

#include "model/choice.hpp"

namespace crushbox {

// the contact method: solver.method, and which method reads a key (KeyDoc; `both` is no word)
enum class Method { both, box2d, soft };
template <> struct ChoiceWords<Method> {
    static constexpr std::array<std::pair<Method, const char*>, 2> table{{{Method::box2d, "box2d"}, {Method::soft, "soft"}}};
};

// breakage.orientation: the crack plane along the load (split) or turned 90 degrees (along)
enum class Orientation { split, along };
template <> struct ChoiceWords<Orientation> {
    static constexpr std::array<std::pair<Orientation, const char*>, 2> table{
        {{Orientation::split, "split"}, {Orientation::along, "along"}}};
};

// sample.generate.pattern
enum class SamplePattern { lattice, random };
template <> struct ChoiceWords<SamplePattern> {
    static constexpr std::array<std::pair<SamplePattern, const char*>, 2> table{
        {{SamplePattern::lattice, "lattice"}, {SamplePattern::random, "random"}}};
};

// which of sample.generate / discs / bed the file chose (no key of its own)
enum class SampleSource { generate, discs, bed };

// preparation.restore_friction
enum class FrictionRestore { after_unload, before_unload };
template <> struct ChoiceWords<FrictionRestore> {
    static constexpr std::array<std::pair<FrictionRestore, const char*>, 2> table{
        {{FrictionRestore::after_unload, "after_unload"}, {FrictionRestore::before_unload, "before_unload"}}};
};

// piles[].shape
enum class PileShape { flat, open, triangular, polygon };
template <> struct ChoiceWords<PileShape> {
    static constexpr std::array<std::pair<PileShape, const char*>, 4> table{{{PileShape::flat, "flat"},
                                                                             {PileShape::open, "open"},
                                                                             {PileShape::triangular, "triangular"},
                                                                             {PileShape::polygon, "polygon"}}};
};

// where preparation stands (a checkpoint's `preparation` line): start, the three stages, done
enum class PrepStage { start, settle, compact, unload, done };
template <> struct ChoiceWords<PrepStage> {
    static constexpr std::array<std::pair<PrepStage, const char*>, 5> table{{{PrepStage::start, "start"},
                                                                             {PrepStage::settle, "settle"},
                                                                             {PrepStage::compact, "compact"},
                                                                             {PrepStage::unload, "unload"},
                                                                             {PrepStage::done, "done"}}};
};

} // namespace crushbox

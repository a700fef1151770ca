#include "run/stage_loop.hpp"

namespace crushbox {

const char* stage_name(StageKind kind)
{
    switch (kind) {
    case StageKind::settle: return "settle";
    case StageKind::compact: return "compact";
    case StageKind::unload: return "unload";
    case StageKind::drive: return "drive";
    }
    return "";
}

void run_stage(RunContext& ctx, Stage& stage, const std::function<void()>& run_hook)
{
    while (stage.more()) {
        stage.before_step();
        advance_step(ctx);
        stage.after_step();
        if (stage.finished()) break;
        if (run_hook) run_hook();
    }
}

} // namespace crushbox

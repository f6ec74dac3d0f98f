// cases/shipped_scene.cpp -- see shipped_scene.hpp.
#include "cases/shipped_scene.hpp"

#include "drivers/run.hpp"

#include <stdexcept>

namespace adem::verify {

std::vector<double> SceneRun::operator[](const std::string& column) const
{
    try {
        return history.values(column);
    } catch (const std::runtime_error&) {
        throw std::runtime_error("scene " + scene.name + ": no history column " + column);
    }
}

SceneRun run_shipped(const CaseContext& ctx, const std::string& name, bool every_step)
{
    SceneRun r;
    r.read = read_scene((ctx.source_dir / "verification" / "scenes" / (name + ".toml")).string());
    r.scene = r.read;
    Scene& s = r.scene;
    prepare_scene(s);
    r.history.columns = history_columns(s);
    r.history.rows.push_back(history_row(s, s.world));
    step_scene(s, 1, [&](std::int64_t k) {
        if (every_step || records_history(s, k)) r.history.rows.push_back(history_row(s, s.world));
    });
    return r;
}

}  // namespace adem::verify

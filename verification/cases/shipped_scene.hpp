// cases/shipped_scene.hpp -- a shipped scene (verification/scenes/NAME.toml) run in memory as
// `asphalt-dem run` runs it (drivers/run.hpp: prepare_scene, step_scene, history_row),
// nothing written; its history by column name.
#pragma once
#include "io/history.hpp"
#include "io/scene.hpp"
#include "suite/case.hpp"

#include <string>

namespace adem::verify {

struct SceneRun {
    Scene read;        // the scene as read, before the run
    Scene scene;       // the scene run: its World as the run left it (prepared: dt known)
    History history;   // the rows of drivers/run.hpp history_row()
    // Every value of one history column; std::runtime_error naming the scene when absent.
    std::vector<double> operator[](const std::string& column) const;
};

// Rows: after every step (every_step), or where the scene's own output.history_every puts
// them, exactly the rows of its NAME.csv.
SceneRun run_shipped(const CaseContext& ctx, const std::string& name, bool every_step);

}  // namespace adem::verify

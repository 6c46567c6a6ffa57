#pragma once
// ukemi as a library (docs/library.md): load a scenario, run it with a built-in strategy or
// your own ControlHook, read the expectation results and metrics, write the standard outputs.
#include "engine/model/robot_model.h"
#include "engine/world/control_hook.h"
#include "ukemi/controller_registry.h"
#include "ukemi/data_dirs.h"
#include "ukemi/load_options.h"
#include "ukemi/loaded_scene.h"
#include "ukemi/outputs.h"
#include "ukemi/run_options.h"
#include "ukemi/run_result.h"
#include "ukemi/simulate.h"
#include "ukemi/version.h"

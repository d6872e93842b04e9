#pragma once
/// @file
/// Umbrella header: includes the whole public API of selfmodel.
#include "selfmodel/core/checksum.hpp"
#include "selfmodel/core/config.hpp"
#include "selfmodel/core/error.hpp"
#include "selfmodel/core/io.hpp"
#include "selfmodel/core/log.hpp"
#include "selfmodel/core/npy.hpp"
#include "selfmodel/core/paths.hpp"
#include "selfmodel/core/progress.hpp"
#include "selfmodel/core/rng.hpp"
#include "selfmodel/core/run_dir.hpp"
#include "selfmodel/core/stats.hpp"
#include "selfmodel/core/version.hpp"
#include "selfmodel/sim/robot_model.hpp"
#include "selfmodel/sim/world.hpp"

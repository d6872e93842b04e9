#pragma once
/// @file
/// Umbrella header: includes the whole public API of selfmodel.
#include "selfmodel/core/binary_io.hpp"
#include "selfmodel/core/checksum.hpp"
#include "selfmodel/core/error.hpp"
#include "selfmodel/core/io.hpp"
#include "selfmodel/core/rng.hpp"
#include "selfmodel/core/version.hpp"
#include "selfmodel/nn/adam.hpp"
#include "selfmodel/nn/loss.hpp"
#include "selfmodel/nn/mlp.hpp"
#include "selfmodel/nn/running_mean_std.hpp"
#include "selfmodel/nn/serialize.hpp"

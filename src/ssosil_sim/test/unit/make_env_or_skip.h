#pragma once
// Tests that render skip (GTEST_SKIP) when no headless GL context can be created.

#include <gtest/gtest.h>

#include <memory>

#include "ssosil_sim/env.h"
#include "ssosil_sim/errors.h"

// Creates `var` through makeEnv(), or skips the test when no GL context is available.
#define MAKE_ENV_OR_SKIP(var, config)                       \
  std::unique_ptr<Env> var;                                 \
  try {                                                     \
    var = makeEnv(config);                                  \
  } catch (const RenderError& e) {                          \
    GTEST_SKIP() << "no headless GL context: " << e.what(); \
  }

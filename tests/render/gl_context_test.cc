#include "render/gl_context.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>

#include "render/gl_drawer.h"

namespace auvsim {
namespace {

using ::testing::HasSubstr;

TEST(GlContext, EglSurfacelessRunsOnLlvmpipe) {
  const auto context = CreateGlContext("egl");
  EXPECT_EQ(context->backend(), "egl");
  EXPECT_THAT(context->renderer(), HasSubstr("llvmpipe"));
}

// EGL contexts share the process's one surfaceless display: closing one must leave the others
// usable (an eglTerminate per context made the survivor fail with EGL_BAD_DISPLAY).
TEST(GlContext, EglContextOutlivesAnotherOne) {
  auto first = CreateGlContext("egl");
  const auto second = CreateGlContext("egl");
  first.reset();
  EXPECT_NO_THROW(second->MakeCurrent());
  EXPECT_NO_THROW(GlDrawer(*second, 8, 8, /*msaa_samples=*/0));  // compiles and links shaders
  EXPECT_NO_THROW(CreateGlContext("egl")->MakeCurrent());
}

TEST(GlContext, AutoPrefersEgl) {
  std::string note;
  const auto context = CreateGlContext("auto", &note);
  EXPECT_EQ(context->backend(), "egl");
  EXPECT_TRUE(note.empty()) << note;
}

// With no EGL vendor library for glvnd to load, "auto" falls back to OSMesa and says why. In a
// fresh process (threadsafe death-test style re-executes the binary), because glvnd reads the
// variable once, at its first EGL call.
TEST(GlContext, AutoFallsBackToOsMesaWhenEglIsMissing) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(
      {
        setenv("__EGL_VENDOR_LIBRARY_FILENAMES", "/nonexistent/no_vendor.json", 1);
        std::string note;
        const auto context = CreateGlContext("auto", &note);
        std::fprintf(stderr, "backend=%s note=%s\n", context->backend().c_str(), note.c_str());
        std::exit(context->backend() == "osmesa" && !note.empty() ? 0 : 1);
      },
      ::testing::ExitedWithCode(0), HasSubstr("backend=osmesa note=egl: "));
}

}  // namespace
}  // namespace auvsim

// The style flags of the commands: one --KEY per row of the frame library's style table.
#include "tools/app/style_flags.h"

#include <gtest/gtest.h>

using ramus::frame::StyleSettings;

TEST(StyleFlags, FlagsRegisterOnTheCommand) {
    CLI::App app;
    ramus::app::StyleFlags flags;
    ramus::app::add_style_flags(app, flags);
    const char* argv[] = {
        "x", "--style", "contour,scalar", "--contour-dashed", "true", "--scalar-min", "-2"};
    app.parse(7, const_cast<char**>(argv));
    const StyleSettings o = ramus::app::resolve_style_options(flags);
    EXPECT_EQ(o.params.styles, ramus::passes::kStyleContour | ramus::passes::kStyleScalar);
    EXPECT_TRUE(o.params.contour.dashed);
    EXPECT_EQ(o.scalar_min, -2.0f);
    EXPECT_TRUE(o.is_set("scalar-min"));
    EXPECT_FALSE(o.is_set("scalar-max"));
}

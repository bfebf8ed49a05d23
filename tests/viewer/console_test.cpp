// The viewer's Python console, headless: lines run against the viewer's state, as the panels edit it.
#include "console.h"
#include "session.h"

#include <gtest/gtest.h>

#include <algorithm>

using namespace retarget2d;
using namespace retarget2d::viewer;

namespace {

const std::string kData = RETARGET2D_SOURCE_DIR "/data/";

struct ConsoleTest : ::testing::Test {
  static Session& session() {
    static Session s(kData + "motions/horse-gallop", kData + "characters/camel/image.png");
    return s;
  }
  // The lines the console logged for `line` (after its echo).
  std::vector<std::string> run(const std::string& line) {
    const size_t before = console.log().size();
    console.run(line, state, session());
    return {console.log().begin() + static_cast<std::ptrdiff_t>(before) + 1, console.log().end()};
  }
  Console console{RETARGET2D_PYTHON_DIR};
  ViewState state;
};

} // namespace

TEST_F(ConsoleTest, RunsPythonAndEchoesExpressions) {
  EXPECT_EQ(run("1 + 1"), std::vector<std::string>{"2"});
  EXPECT_EQ(run("print('a'); print('b')"), (std::vector<std::string>{"a", "b"}));
  EXPECT_TRUE(run("x = 3").empty());
  EXPECT_EQ(run("x * 2"), std::vector<std::string>{"6"}); // one scope from line to line
  const auto error = run("1 / 0");
  ASSERT_EQ(error.size(), 1u);
  EXPECT_EQ(error[0].rfind("ZeroDivisionError", 0), 0u) << error[0];
  EXPECT_EQ(run("def f(:").size(), 1u); // a syntax error: one line, no crash
  EXPECT_EQ(console.log()[console.log().size() - 2], ">>> def f(:");
}

TEST_F(ConsoleTest, ViewEditsTheStateAsThePanelsDo) {
  session().update(state);
  EXPECT_EQ(run("view.frames"), std::vector<std::string>{"24"});
  run("view.frame = 7");
  EXPECT_EQ(state.frame, 7);
  EXPECT_FALSE(state.match_dirty);
  run("view.eta = 0.75");
  EXPECT_FLOAT_EQ(state.eta, 0.75f);
  EXPECT_TRUE(state.match_dirty);
  run("view.matcher = 'paper'");
  EXPECT_TRUE(state.paper);
  run("view.beta = 'alpha'");
  EXPECT_EQ(state.beta, Beta::Alpha);
  EXPECT_TRUE(state.beta_dirty);
  run("view.beta = 1.5");
  EXPECT_EQ(state.beta, Beta::Number);
  EXPECT_FLOAT_EQ(state.beta_value, 1.5f);
  EXPECT_EQ(run("view.beta"), std::vector<std::string>{"1.5"});
  const auto bad = run("view.beta = 'wide'");
  ASSERT_EQ(bad.size(), 1u);
  EXPECT_NE(bad[0].find("must be one, alpha or a positive number"), std::string::npos) << bad[0];
  EXPECT_FLOAT_EQ(state.beta_value, 1.5f); // unchanged
  EXPECT_EQ(run("view.vertices.shape"),
            std::vector<std::string>{"(" + std::to_string(session().shown().V.rows()) + ", 2)"});
  EXPECT_EQ(run("len(view.pairs) >= 3"), std::vector<std::string>{"True"});
  run("view.zoom = 2; view.pan = (10, -5)");
  EXPECT_FLOAT_EQ(state.zoom, 2);
  EXPECT_FLOAT_EQ(state.pan_y, -5);
  EXPECT_EQ(run("view.zoom = 0").size(), 1u); // refused
  EXPECT_FLOAT_EQ(state.zoom, 2);
  run("view.export('/somewhere/camel', 'obj,gif')"); // written by the session after the line
  EXPECT_TRUE(state.export_dirty);
  EXPECT_EQ(std::string(state.export_dir.data()), "/somewhere/camel");
  EXPECT_EQ(std::string(state.export_formats.data()), "obj,gif");
}

TEST_F(ConsoleTest, TheModuleImports) {
  EXPECT_EQ(run("import retarget2d; len(retarget2d.read_sequence('" + kData + "motions/horse-gallop'))"),
            std::vector<std::string>{"24"});
}

// Run configs and study files refuse a key given twice, naming the file, line, column and key.
#include <gtest/gtest.h>

#include "core/train/run_config.h"
#include "core/train/study_file.h"
#include "tests/core/train/test_scene_catalog.h"
#include "tests/core/train/train_test_support.h"

namespace dojo::core {
namespace {

// The InputError `f` throws (one saying "none" when it throws nothing).
template <class F>
InputError errorOf(F f) {
  try {
    f();
  } catch (const InputError& e) {
    return e;
  }
  return InputError({}, "none");
}

TEST(DuplicateKeys, RunConfigRefusesAKeyGivenTwice) {
  const InputError e = errorOf([] {
    testing::configFromText(testing::testSceneCatalog(),
                            "scene:\n  id: counting\ntrainer:\n  steps: 100\n  seed: 1\n  steps: 200\n");
  });
  EXPECT_STREQ(e.what(), "test.yaml:6:3: trainer.steps: duplicate key 'steps' (first at line 4, column 3)");
  // A section given twice is refused the same way.
  EXPECT_EQ(errorOf([] {
              testing::configFromText(testing::testSceneCatalog(), "scene: {id: counting}\nscene: {id: counting}\n");
            })
                .where()
                .line,
            2);
}

TEST(DuplicateKeys, StudyFileRefusesAKeyGivenTwice) {
  const InputError e =
      errorOf([] { parseStudyText("seeds: 3\nbase:\n  scene: {id: counting}\nseeds: 4\n", "study.yaml", "."); });
  EXPECT_EQ(e.where().file, "study.yaml");
  EXPECT_EQ(e.where().line, 4);
  EXPECT_EQ(e.where().column, 1);
  EXPECT_EQ(e.where().key, "seeds");
  EXPECT_EQ(e.message(), "duplicate key 'seeds' (first at line 1, column 1)");
}

}  // namespace
}  // namespace dojo::core

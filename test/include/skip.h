// Tests whose data is absent exit with ctest's skip code (77, SKIP_RETURN_CODE in
// test/CMakeLists.txt), so that ctest shows them as Skipped, never as Passed.
// Include instead of defining CATCH_CONFIG_MAIN; skip with SP_SKIP("why").
#ifndef SP_TEST_SKIP_H
#define SP_TEST_SKIP_H

#define CATCH_CONFIG_RUNNER
#include <catch2/catch.hpp>

namespace sp_test {
inline bool& skipped()
{
  static bool s = false;
  return s;
}
} // namespace sp_test

#define SP_SKIP(why)                        \
  do                                        \
  {                                         \
    WARN("SKIPPED: " << why);               \
    sp_test::skipped() = true;              \
    return;                                 \
  } while(false)

int main(int argc, char** argv)
{
  const int result = Catch::Session().run(argc, argv);
  return (result == 0 && sp_test::skipped()) ? 77 : result;
}

#endif // SP_TEST_SKIP_H

// The main of every engine test: GoogleTest's, except that a run in which something was
// skipped and nothing failed exits with kSkipped, which ctest reports as "Skipped"
// (SKIP_RETURN_CODE in tests/CMakeLists.txt) instead of counting it as passed.

#include <gtest/gtest.h>

namespace {
constexpr int kSkipped = 77; // the Automake convention
}

int main(int argc, char **argv)
{
    ::testing::InitGoogleTest(&argc, argv);
    const int rc = RUN_ALL_TESTS();
    if (rc == 0 && ::testing::UnitTest::GetInstance()->skipped_test_count() > 0)
        return kSkipped;
    return rc;
}

// Gives every test binary the environment the tests read (MESO_SOURCE_DIR, MESO_BINARY_DIR,
// MESO_EXE), from paths fixed at configure time, unless the caller set them already. A static
// initializer, so that a test binary run by hand behaves as under CTest.
#include <cstdlib>

namespace {

struct TestEnvironment {
    TestEnvironment() {
        setenv("MESO_SOURCE_DIR", MESO_TEST_SOURCE_DIR, 0);
        setenv("MESO_BINARY_DIR", MESO_TEST_BINARY_DIR, 0);
        setenv("MESO_EXE", MESO_TEST_EXE, 0);
    }
};

const TestEnvironment kEnvironment;

} // namespace

#pragma once
// Where the tests find the repository, the executable and their scratch folder.
// Defined in one file that CMake generates (build/tests/test_paths.cpp), so that
// no test source depends on where the tree lives: ccache then serves another
// clone's objects (CI in a fresh folder, a second build tree).
namespace ocmb::test {
extern const char* const kSourceDir;  ///< the repository root
extern const char* const kExe;        ///< the ocmb executable under test
extern const char* const kTestTmp;    ///< scratch folder of this build's tests
extern const char* const kPython;     ///< the Python interpreter CMake found (Python_EXECUTABLE)
}  // namespace ocmb::test

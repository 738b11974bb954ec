// GoogleTest's main with a QCoreApplication, so that widgets::Job's timers and signals run
// on this (the "GUI") thread as they do in adit-studio.
#include <gtest/gtest.h>

#include <QCoreApplication>

#if defined(__SANITIZE_THREAD__)
#include <tbb/global_control.h>

// ThreadSanitizer's suppressions, built in so that every run of the program (ctest's test
// discovery included) has them. Only libraries we do not build are named: their code is not
// instrumented, so what TSan sees of their locking is partial.
//  - libOpenNI2 (loaded with PCL's io) unlocks a mutex from another thread in its static
//    initialisation, before main.
//  - libembree3 hands memory between the threads that build scenes through its own
//    lock-free allocator, which TSan cannot see (two simulations at once).
//  - libgdal (OpenCV's image codecs load it) takes its own two mutexes in both orders
//    within one thread when a map image is written; neither is ours.
extern "C" const char* __tsan_default_suppressions() {
  return "called_from_lib:libOpenNI2.so\n"
         "called_from_lib:libembree3.so\n"
         "deadlock:libgdal.so\n";
}
#endif

int main(int argc, char** argv) {
#if defined(__SANITIZE_THREAD__)
  // TBB (and Embree, which builds its scenes on TBB) is not instrumented, so TSan cannot see
  // its joins and would report every parallel_for's results as raced. With one thread TBB
  // runs each loop on the thread that calls it: the threads left are the ones under test.
  tbb::global_control oneThread(tbb::global_control::max_allowed_parallelism, 1);
#endif
  QCoreApplication app(argc, argv);
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}

# file-format tests (owned by the file-format work): TUM/KITTI, PCD/PLY, map_server maps, PGM.
adit_gtest(adit_io_files_tests io
  DEPS adit_io_files adit_io_pcl
  SOURCES
    engine/io/trajectory_file_test.cpp
    engine/io/point_cloud_file_test.cpp
    engine/io/grid_map_file_test.cpp
    engine/io/pgm_test.cpp
    engine/io/text_lines_test.cpp)

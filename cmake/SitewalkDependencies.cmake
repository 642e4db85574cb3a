# Every third-party dependency is found here, once, from Debian's packages.
# PCL and VTK are asked for the parts we use only: Debian's VTK Qt module is built
# against Qt 5, and a process must never load Qt 5 and Qt 6 (tests/check_no_qt5.sh checks every program).
find_package(Qt6 6.4 REQUIRED COMPONENTS Core Network Sql Concurrent Test)
if(SITEWALK_BUILD_GUI)
  find_package(Qt6 6.4 REQUIRED COMPONENTS Gui Widgets OpenGLWidgets LinguistTools)
  # The console's laptop-camera walk-through needs it; say which package to install.
  find_package(Qt6 6.4 QUIET COMPONENTS Multimedia)
  if(NOT TARGET Qt6::Multimedia)
    message(FATAL_ERROR "Qt 6 Multimedia not found: install the Debian package "
                        "qt6-multimedia-dev (scripts/setup.sh does), or configure with "
                        "-DSITEWALK_BUILD_GUI=OFF for the CLI only.")
  endif()
endif()
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(GTest REQUIRED)
find_package(Threads REQUIRED)
find_package(octomap REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs videoio)
find_package(ZLIB REQUIRED)
# minizip (Debian libminizip-dev) reads the BCF archives back in the tests: a ZIP reader that is
# not our own writer.
find_package(PkgConfig REQUIRED)
pkg_check_modules(MINIZIP REQUIRED IMPORTED_TARGET minizip)
find_package(CycloneDDS REQUIRED)
find_package(VTK 9.1 REQUIRED COMPONENTS
  CommonCore CommonDataModel CommonTransforms FiltersSources FiltersGeneral FiltersCore
  RenderingCore RenderingOpenGL2 RenderingFreeType RenderingAnnotation InteractionStyle
  IOGeometry IOPLY IOImage ImagingCore)

# PCL: an imported target of our own over just the libraries we link (never
# ${PCL_LIBRARIES}, which drags VTK::GUISupportQt and with it Qt 5).
find_path(PCL_INCLUDE_DIR pcl/point_types.h PATH_SUFFIXES pcl-1.13 pcl-1.12)
foreach(part common kdtree search filters registration io octree features sample_consensus)
  find_library(PCL_${part}_LIBRARY NAMES pcl_${part})
  if(PCL_${part}_LIBRARY AND NOT TARGET sitewalk::pcl_${part})
    add_library(sitewalk::pcl_${part} UNKNOWN IMPORTED)
    set_target_properties(sitewalk::pcl_${part} PROPERTIES
      IMPORTED_LOCATION ${PCL_${part}_LIBRARY}
      INTERFACE_INCLUDE_DIRECTORIES "${PCL_INCLUDE_DIR}")
    target_link_libraries(sitewalk::pcl_${part} INTERFACE Eigen3::Eigen)
  endif()
endforeach()
find_package(Boost QUIET)
if(Boost_FOUND AND TARGET sitewalk::pcl_common)
  set_property(TARGET sitewalk::pcl_common APPEND PROPERTY INTERFACE_INCLUDE_DIRECTORIES ${Boost_INCLUDE_DIRS})
endif()

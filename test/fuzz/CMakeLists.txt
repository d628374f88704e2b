# libFuzzer targets (scripts/fuzz.sh; top-level option VP_FUZZ, with VP_CORE_ONLY). The whole
# build is compiled with clang and -fsanitize=fuzzer-no-link,address,undefined (fuzz.sh sets
# it), so the core libraries carry the coverage counters; each target here links libFuzzer's
# main. fuzz_make_seeds writes the binary fuzzers' seeds with the current file formats.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "VP_FUZZ needs clang (libFuzzer): configure with CXX=clang++")
endif()

function(vp_fuzzer name)
  add_executable(${name} ${ARGN})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(${name} PRIVATE VP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endfunction()

vp_fuzzer(fuzz_stl fuzz_stl.cpp)
target_link_libraries(fuzz_stl vp_dem)
vp_fuzzer(fuzz_yaml fuzz_yaml.cpp)
target_link_libraries(fuzz_yaml vp_coupling vp_calib)
vp_fuzzer(fuzz_checkpoint fuzz_checkpoint.cpp)
target_link_libraries(fuzz_checkpoint vp_dem)
vp_fuzzer(fuzz_bed fuzz_bed.cpp)
target_link_libraries(fuzz_bed vp_dem)
vp_fuzzer(fuzz_csv fuzz_csv.cpp)
target_link_libraries(fuzz_csv vp_calib)

# The coupling messages: their C++ headers generated from msg/ with Debian's gencpp (as catkin's
# generate_messages does), and src/ros/conversions.cpp compiled here against the ROS headers
# in /usr/include, so no catkin workspace is needed.
find_program(VP_GENCPP gen_cpp.py PATHS /usr/lib/gencpp REQUIRED)
find_program(VP_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)
find_path(VP_STD_MSGS_DIR Header.msg PATHS /usr/share/std_msgs/msg REQUIRED)
find_path(VP_GEOMETRY_MSGS_DIR Pose.msg PATHS /usr/share/geometry_msgs/msg REQUIRED)
find_path(VP_GENCPP_TEMPLATES msg.h.template PATHS /usr/share/gencpp REQUIRED)
find_path(VP_XMLRPCPP_INCLUDE XmlRpcValue.h PATH_SUFFIXES xmlrpcpp REQUIRED)
foreach(lib rostime roscpp_serialization xmlrpcpp cpp_common)
  find_library(VP_LIB_${lib} ${lib} REQUIRED)
  list(APPEND VP_ROS_LIBS ${VP_LIB_${lib}})
endforeach()
set(VP_MSG_INCLUDE ${CMAKE_CURRENT_BINARY_DIR}/msg_include)
file(GLOB VP_MSGS ${PROJECT_SOURCE_DIR}/msg/*.msg)
set(VP_MSG_HEADERS)
foreach(msg ${VP_MSGS})
  get_filename_component(name ${msg} NAME_WE)
  set(header ${VP_MSG_INCLUDE}/virtual_planter/${name}.h)
  add_custom_command(OUTPUT ${header}
    COMMAND ${VP_PYTHON3} ${VP_GENCPP} ${msg} -Ivirtual_planter:${PROJECT_SOURCE_DIR}/msg
      -Istd_msgs:${VP_STD_MSGS_DIR} -Igeometry_msgs:${VP_GEOMETRY_MSGS_DIR} -p virtual_planter
      -o ${VP_MSG_INCLUDE}/virtual_planter -e ${VP_GENCPP_TEMPLATES}
    DEPENDS ${VP_MSGS} VERBATIM)
  list(APPEND VP_MSG_HEADERS ${header})
endforeach()
add_custom_target(vp_fuzz_messages DEPENDS ${VP_MSG_HEADERS})
add_library(vp_fuzz_conversions STATIC ${PROJECT_SOURCE_DIR}/src/ros/conversions.cpp)
target_include_directories(vp_fuzz_conversions PUBLIC ${VP_MSG_INCLUDE} ${VP_XMLRPCPP_INCLUDE})
target_link_libraries(vp_fuzz_conversions PUBLIC vp_coupling yaml-cpp ${VP_ROS_LIBS})
add_dependencies(vp_fuzz_conversions vp_fuzz_messages)

vp_fuzzer(fuzz_coupling_msg fuzz_coupling_msg.cpp)
target_link_libraries(fuzz_coupling_msg vp_fuzz_conversions)

add_executable(fuzz_make_seeds make_seeds.cpp)
target_link_libraries(fuzz_make_seeds vp_dem vp_fuzz_conversions)

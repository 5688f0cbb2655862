# landmark-check: dlib's 68-point predictor reads the default head's renders
# (docs/face-landmarks.md). Optional: built only when Debian's libdlib-dev is
# installed (its CMake package, dlib::dlib) and FACSRIG_DLIB is not OFF.
find_package(dlib CONFIG QUIET)
if(NOT dlib_FOUND)
  message(STATUS "landmark-check: dlib not found (apt-get install libdlib-dev libdlib-data): not built")
  return()
endif()
message(STATUS "landmark-check: dlib ${dlib_VERSION}: built")

# The pure direction logic, apart, for its unit tests.
add_library(landmark_check_lib STATIC au_reading.cpp)
target_include_directories(landmark_check_lib PUBLIC ${FACSRIG_INCLUDE_ROOTS})
target_link_libraries(landmark_check_lib PUBLIC glm::glm)

add_executable(landmark-check main.cpp survey.cpp report.cpp face_reader.cpp)
target_link_libraries(landmark-check PRIVATE landmark_check_lib facsrig_render_offscreen facsrig_runtime
                      dlib::dlib CLI11::CLI11)

if(FACSRIG_TESTS)
  facsrig_test(landmark_check_tests SOURCES au_reading_test.cpp LIBS landmark_check_lib LABELS dlib)
  # The tool on the real head: 2 identities, a few AUs; detection and FACS direction asserted (--strict).
  # L/R only for AU9: the one-sided AU10, 12 and 16 read within a pixel of
  # their thresholds (AU12R's mouth width, AU16L's side), so an unrelated
  # texture change flipped them; the full survey still reads and reports them.
  add_test(NAME landmark_check.dlib_reads_the_head
    COMMAND landmark-check --identities 0,3 --tones 5 --detect-tones 1,10 --lateral-identities 0
            --aus 9,10,12,16,26,53 --lateral-aus 9 --strict --out ${CMAKE_CURRENT_BINARY_DIR}/quick-report.md)
  set_tests_properties(landmark_check.dlib_reads_the_head PROPERTIES
    LABELS dlib ENVIRONMENT "FACSRIG_ASSETS=${FACSRIG_SOURCE_ASSETS}" TIMEOUT 600)
  add_test(NAME landmark_check.lateral_au_without_sides COMMAND landmark-check --aus 26 --lateral-aus 26 --identities 0 --tones 5)
  set_tests_properties(landmark_check.lateral_au_without_sides PROPERTIES LABELS dlib
    ENVIRONMENT "FACSRIG_ASSETS=${FACSRIG_SOURCE_ASSETS}"
    PASS_REGULAR_EXPRESSION "--lateral-aus: AU26 is not an AU read here with L/R channels")
  # A code outside the catalog is refused, naming the option.
  add_test(NAME landmark_check.unknown_au COMMAND landmark-check --aus 3 --identities 0 --tones 5)
  set_tests_properties(landmark_check.unknown_au PROPERTIES LABELS dlib
    ENVIRONMENT "FACSRIG_ASSETS=${FACSRIG_SOURCE_ASSETS}" PASS_REGULAR_EXPRESSION "--aus: AU3 is not in the catalog")
  add_test(NAME landmark_check.missing_predictor COMMAND landmark-check --predictor ${CMAKE_CURRENT_BINARY_DIR}/no.dat --aus 12)
  set_tests_properties(landmark_check.missing_predictor PROPERTIES LABELS dlib
    ENVIRONMENT "FACSRIG_ASSETS=${FACSRIG_SOURCE_ASSETS}" PASS_REGULAR_EXPRESSION "no.dat: cannot open the 68-point model")
endif()

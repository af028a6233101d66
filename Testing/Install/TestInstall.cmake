# ctest script: install the build tree into a fresh prefix, build a downstream project against
# it with find_package(Monocle), run it, and import the installed Python package.
# -DBUILD_DIR= -DSOURCE_DIR= -DWORK_DIR= -DPHOTO= -DPYTHON= -DPYTHON_DESTINATION=
file(REMOVE_RECURSE "${WORK_DIR}")
set(prefix "${WORK_DIR}/prefix")
function (run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  message(STATUS "${out}")
  if (NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif ()
endfunction ()
run("${CMAKE_COMMAND}" --install "${BUILD_DIR}" --prefix "${prefix}")
foreach (f lib/cmake/Monocle/MonocleConfig.cmake include/monocle/vtkMonocleSaliency.h
           include/monocle/core/Saliency.h bin/monocle-saliency)
  if (NOT EXISTS "${prefix}/${f}")
    message(FATAL_ERROR "not installed: ${f}")
  endif ()
endforeach ()
run("${CMAKE_COMMAND}" -S "${SOURCE_DIR}/Testing/Install/consumer" -B "${WORK_DIR}/build"
    "-DCMAKE_PREFIX_PATH=${prefix}" -DCMAKE_BUILD_TYPE=Release)
run("${CMAKE_COMMAND}" --build "${WORK_DIR}/build" -j2)
run("${WORK_DIR}/build/consumer" "${PHOTO}")
run("${WORK_DIR}/build/core-consumer")
set(pythonpath "${prefix}/${PYTHON_DESTINATION}")
if (NOT EXISTS "${pythonpath}/monocle/__init__.py")
  message(FATAL_ERROR "the Python package is not installed in ${pythonpath}")
endif ()
run("${CMAKE_COMMAND}" -E env "PYTHONPATH=${pythonpath}" "${PYTHON}" -c
    "import monocle, os; s = monocle.vtkMonocleSaliency(); assert monocle.__file__.startswith('${prefix}'), monocle.__file__; print('installed monocle', monocle.__version__, s.GetClassName())")
run("${prefix}/bin/monocle-saliency" "${PHOTO}" --out "${WORK_DIR}/maps")
message(STATUS "INSTALL OK")

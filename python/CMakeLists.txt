# The Python module `selfmodel` (pybind11): python/selfmodel/*.py plus the extension
# selfmodel._core, laid out under ${CMAKE_BINARY_DIR}/python so that
# PYTHONPATH=build/python python3 -c "import selfmodel" works from the build tree.
set(SELFMODEL_PYTHON_DIR ${CMAKE_BINARY_DIR}/python)
set(SELFMODEL_PYTHON_SOURCES __init__.py _env.py _spaces.py)

pybind11_add_module(selfmodel_python MODULE
  src/module.cpp src/env_bindings.cpp src/model_bindings.cpp)
set_target_properties(selfmodel_python PROPERTIES
  OUTPUT_NAME _core
  LIBRARY_OUTPUT_DIRECTORY ${SELFMODEL_PYTHON_DIR}/selfmodel)
target_link_libraries(selfmodel_python PRIVATE selfmodel::selfmodel nlohmann_json::nlohmann_json)
target_compile_options(selfmodel_python PRIVATE ${SELFMODEL_WARNINGS})
# The Python sources are copied beside the extension whenever they change.
set(_py_outputs "")
foreach(f ${SELFMODEL_PYTHON_SOURCES})
  add_custom_command(OUTPUT ${SELFMODEL_PYTHON_DIR}/selfmodel/${f}
    COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/selfmodel/${f}
            ${SELFMODEL_PYTHON_DIR}/selfmodel/${f}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/selfmodel/${f} VERBATIM)
  list(APPEND _py_outputs ${SELFMODEL_PYTHON_DIR}/selfmodel/${f})
endforeach()
add_custom_target(selfmodel_python_files ALL DEPENDS ${_py_outputs})
add_dependencies(selfmodel_python selfmodel_python_files)

# Installed as <prefix>/${SELFMODEL_PYTHON_INSTALL_DIR}/selfmodel; the extension finds the
# installed libselfmodel relative to itself.
set(SELFMODEL_PYTHON_INSTALL_DIR "lib/python3/dist-packages" CACHE STRING
    "Where cmake --install puts the Python package, relative to the prefix")
file(RELATIVE_PATH _py_to_lib /${SELFMODEL_PYTHON_INSTALL_DIR}/selfmodel /${CMAKE_INSTALL_LIBDIR})
set_target_properties(selfmodel_python PROPERTIES INSTALL_RPATH "$ORIGIN/${_py_to_lib}")
install(TARGETS selfmodel_python LIBRARY DESTINATION ${SELFMODEL_PYTHON_INSTALL_DIR}/selfmodel)
foreach(f ${SELFMODEL_PYTHON_SOURCES})
  install(FILES selfmodel/${f} DESTINATION ${SELFMODEL_PYTHON_INSTALL_DIR}/selfmodel)
endforeach()

execute_process(COMMAND ${Python3_EXECUTABLE} -c "import pytest"
                RESULT_VARIABLE _pytest_rc OUTPUT_QUIET ERROR_QUIET)
if(SELFMODEL_BUILD_TESTS AND NOT _pytest_rc EQUAL 0)
  message(WARNING "selfmodel: the Python tests need pytest for ${Python3_EXECUTABLE} (python3-pytest; bash scripts/install-deps.sh); not registered")
endif()
if(SELFMODEL_BUILD_TESTS AND _pytest_rc EQUAL 0)
  # The C++ side of the Python tests and benchmark: runs BulletVecEnv / SelfModel on arrays
  # written by the tests and writes what C++ computed (python/tests/cpp_reference.cpp).
  add_executable(selfmodel_pyref tests/cpp_reference.cpp)
  target_link_libraries(selfmodel_pyref PRIVATE selfmodel::selfmodel)
  target_compile_options(selfmodel_pyref PRIVATE ${SELFMODEL_WARNINGS})
  set_target_properties(selfmodel_pyref PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)
  file(GLOB SELFMODEL_PYTESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_*.py)
  foreach(t ${SELFMODEL_PYTESTS})
    get_filename_component(name ${t} NAME_WE)
    add_test(NAME python_${name}
             COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${t})
    set_tests_properties(python_${name} PROPERTIES LABELS python TIMEOUT 600
      ENVIRONMENT "PYTHONPATH=${SELFMODEL_PYTHON_DIR};SELFMODEL_PYREF=$<TARGET_FILE:selfmodel_pyref>;SELFMODEL_BINARY_DIR=${CMAKE_BINARY_DIR};SELFMODEL_TEST_DATA_DIR=${CMAKE_SOURCE_DIR}/tests/data;PYTHONDONTWRITEBYTECODE=1")
  endforeach()
endif()

# The Python module `singc` (docs/python.md): the frontend, codegen and runtime in the Python
# process through a pybind11 extension, _singc, and the package around it. The build tree's
# package is build/python/singc (PYTHONPATH=build/python); `cmake --install` puts it in the
# interpreter's site-packages, with the runtime package of the install.
set(package "${CMAKE_BINARY_DIR}/python/singc")

# NO_EXTRAS: no link-time optimization, whose serial LTRANS jobs GCC warns about.
pybind11_add_module(_singc NO_EXTRAS src/module.cpp src/model_library.cpp)
target_link_libraries(_singc PRIVATE singc_codegen singc::runtime)
set_target_properties(_singc PROPERTIES LIBRARY_OUTPUT_DIRECTORY "${package}")
singc_warnings(_singc)
# The extension is a shared object: the static libraries it takes in must be PIC.
set_target_properties(singc_frontend singc_codegen PROPERTIES POSITION_INDEPENDENT_CODE ON)

# The pure-Python files, copied next to the extension at build time.
set(sources __init__.py result.py)
foreach(file ${sources})
  add_custom_command(OUTPUT "${package}/${file}"
    COMMAND ${CMAKE_COMMAND} -E copy "${CMAKE_CURRENT_SOURCE_DIR}/singc/${file}" "${package}/${file}"
    DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/singc/${file}")
  list(APPEND copied "${package}/${file}")
endforeach()
add_custom_target(singc_python ALL DEPENDS ${copied})
add_dependencies(_singc singc_python)
# Where the interpreter finds packages installed under a prefix, relative to it (Debian's
# python3: lib/python3.X/dist-packages), so that `cmake --install --prefix P` puts the package
# under P too; the installed package finds the runtime package and library relative to itself.
execute_process(COMMAND "${Python_EXECUTABLE}" -c [=[
import sysconfig
site = sysconfig.get_path("platlib", "posix_prefix", vars={"platbase": "", "base": ""})
if "dist-packages" in sysconfig.get_path("platlib"):
    site = site.replace("site-packages", "dist-packages")
print(site.lstrip("/"))]=]
  OUTPUT_VARIABLE site OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE status)
if(NOT status EQUAL 0 OR site STREQUAL "")
  message(FATAL_ERROR "cannot ask ${Python_EXECUTABLE} where its packages go")
endif()
set(SINGC_PYTHON_INSTALL_DIR "${site}" CACHE STRING
  "where cmake --install puts the singc package, relative to the prefix")
file(RELATIVE_PATH to_package "/prefix/${SINGC_PYTHON_INSTALL_DIR}/singc"
  "/prefix/${SINGC_INSTALL_PACKAGE_RELDIR}")
file(RELATIVE_PATH to_libdir "/prefix/${SINGC_PYTHON_INSTALL_DIR}/singc"
  "/prefix/${CMAKE_INSTALL_LIBDIR}")
set_target_properties(_singc PROPERTIES INSTALL_RPATH "$ORIGIN/${to_libdir}")

file(RELATIVE_PATH to_bindir "/prefix/${SINGC_PYTHON_INSTALL_DIR}/singc"
  "/prefix/${CMAKE_INSTALL_BINDIR}")

set(SINGC_PYTHON_PACKAGE_DIR "${SINGC_BUILD_PACKAGE_DIR}")
set(SINGC_PYTHON_SINGPLOT "${CMAKE_BINARY_DIR}/tools/singplot/singplot")
configure_file(singc/_paths.py.in "${package}/_paths.py" @ONLY)
set(SINGC_PYTHON_PACKAGE_DIR "${to_package}")
set(SINGC_PYTHON_SINGPLOT "${to_bindir}/singplot")
configure_file(singc/_paths.py.in "${CMAKE_CURRENT_BINARY_DIR}/install/_paths.py" @ONLY)
install(TARGETS _singc LIBRARY DESTINATION "${SINGC_PYTHON_INSTALL_DIR}/singc")
install(FILES singc/__init__.py singc/result.py "${CMAKE_CURRENT_BINARY_DIR}/install/_paths.py"
  DESTINATION "${SINGC_PYTHON_INSTALL_DIR}/singc")

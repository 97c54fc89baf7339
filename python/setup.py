"""Builds the gaitkin Python package with setuptools from the source tree, for
`pip install --no-build-isolation ./python` (docs/python.md). The extension is the same sources
CMake builds (src/*.cpp) on the headers in ../include; pybind11's headers come from Debian's
pybind11-dev (/usr/include/pybind11), Eigen's from libeigen3-dev, Ceres (gaitkin.gom) from
libceres-dev."""
import os
import re

from setuptools import Extension, setup

HERE = os.path.dirname(os.path.abspath(__file__))
INCLUDE = os.path.join(HERE, "..", "include")

with open(os.path.join(INCLUDE, "gaitkin", "version.hpp")) as f:
    text = f.read()
version = ".".join(re.search(rf"#define GAITKIN_VERSION_{part}\s+(\d+)", text).group(1)
                   for part in ("MAJOR", "MINOR", "PATCH"))

ext = Extension(
    "gaitkin._gaitkin",
    sources=[os.path.join("src", f) for f in ("gaitkin_python.cpp", "kinect.cpp", "gom.cpp")],
    include_dirs=[INCLUDE, "/usr/include/eigen3"],
    define_macros=[("GAITKIN_PYTHON_GOM", "1")],
    extra_compile_args=["-std=c++17", "-O2", "-fvisibility=hidden"],
    # the .vsk reader (libpugixml-dev); gaitkin.gom's Ceres and its logging (libceres-dev)
    libraries=["pugixml", "ceres", "glog"],
    language="c++",
)

setup(
    name="gaitkin",
    version=version,
    description="Clinical gait analysis (Plug-in-Gait, rotations, filters, agreement statistics) "
                "on the gaitkin C++ library",
    packages=["gaitkin"],
    package_data={"gaitkin": ["__init__.pyi", "gom.pyi", "kinect.pyi", "py.typed"]},
    ext_modules=[ext],
    python_requires=">=3.9",
    install_requires=["numpy"],
)

"""pip install --no-build-isolation ./python (offline, Debian's
python3-setuptools and python3-cffi): builds the cffi extension against
the library's headers and links libconing. Point it at a build or an
install: CONING_INCLUDE_DIR (default ../include), CONING_LIBRARY_DIR
(default ../build), CONING_RPATH (default the library dir). The in-tree
build is the CMake target `python` (BUILD/python), which the project's
scripts use."""
from setuptools import setup

setup(
    name="coning",
    version="0.1.0",
    description="Coning stability of spinning vehicles (libconing binding)",
    packages=["coning"],
    cffi_modules=["coning_build.py:ffibuilder"],
    setup_requires=["cffi>=1.15"],
    install_requires=["cffi>=1.15", "numpy", "pandas"],
    extras_require={"xarray": ["xarray"], "progress": ["tqdm"]},
    python_requires=">=3.9",
)

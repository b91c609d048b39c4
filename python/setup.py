"""Builds the extension cograsp._core with the project's CMake (python/CMakeLists.txt).

The CMake build tree is ../build/pip (COGRASP_PIP_BUILD_DIR overrides), configured for
the interpreter running pip, without DDS or benchmarks. The pure-Python part is
python/cograsp/.
"""

import os
import pathlib
import shutil
import subprocess
import sys

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

HERE = pathlib.Path(__file__).resolve().parent
ROOT = HERE.parent


class CMakeExtension(Extension):
    def __init__(self, name):
        super().__init__(name, sources=[])


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        build_dir = pathlib.Path(os.environ.get("COGRASP_PIP_BUILD_DIR", ROOT / "build" / "pip"))
        subprocess.run(["cmake", "-S", str(ROOT), "-B", str(build_dir),
                        "-DCMAKE_BUILD_TYPE=Release", f"-DPython3_EXECUTABLE={sys.executable}",
                        "-DCOGRASP_BUILD_PYTHON=ON", "-DCOGRASP_BUILD_DDS=OFF",
                        "-DCOGRASP_BUILD_BENCHMARKS=OFF"], check=True)
        jobs = os.environ.get("CMAKE_BUILD_PARALLEL_LEVEL", str(os.cpu_count() or 1))
        subprocess.run(["cmake", "--build", str(build_dir), "--target", "cograsp_python",
                        "-j", jobs], check=True)
        built = sorted((build_dir / "python" / "cograsp").glob("_core*.so"))
        if not built:
            raise RuntimeError(f"no _core*.so in {build_dir / 'python' / 'cograsp'}")
        target = pathlib.Path(self.get_ext_fullpath(ext.name))
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(built[-1], target)


setup(ext_modules=[CMakeExtension("cograsp._core")], cmdclass={"build_ext": CMakeBuild})

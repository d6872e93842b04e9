"""cmake --install puts an importable package under <prefix>/lib/python3/dist-packages that
finds the installed libselfmodel and robots (no build tree on its path)."""
import os
import subprocess
import sys


def test_installed_package_imports_and_steps(tmp_path):
    build = os.environ["SELFMODEL_BINARY_DIR"]
    prefix = tmp_path / "prefix"
    subprocess.run(["cmake", "--install", build, "--prefix", str(prefix)], check=True,
                   capture_output=True)
    site = prefix / "lib" / "python3" / "dist-packages"
    code = ("import selfmodel, numpy as np; e = selfmodel.make('hopper', num_envs=2); e.reset(); "
            "o = e.step(np.zeros((2, 3)))[0]; print(selfmodel.__file__, o.shape)")
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "LD_LIBRARY_PATH")}
    env["PYTHONPATH"] = str(site)
    out = subprocess.run([sys.executable, "-c", code], check=True, capture_output=True, text=True,
                         env=env, cwd=tmp_path).stdout
    assert out.startswith(str(site)) and out.strip().endswith("(2, 11)")
    ldd = subprocess.run(["ldd", str(next((site / "selfmodel").glob("_core*.so")))],
                         check=True, capture_output=True, text=True).stdout
    assert str(prefix) in ldd  # the installed libselfmodel, not the build tree's

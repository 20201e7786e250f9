"""cmake --install puts the package in the interpreter's site directory below the
prefix, where it imports and works without the build tree."""

import os
import re
import subprocess
import sys

from conftest import BUILD_DIR, CASES_DIR


def test_the_installed_package_imports_from_the_site_directory(tmp_path):
    with open(os.path.join(BUILD_DIR, "CMakeCache.txt")) as f:
        site = re.search(r"^PUSHCERT_PYTHON_INSTALL_DIR:STRING=(.*)$", f.read(), re.M).group(1)
    prefix = tmp_path / "prefix"
    p = subprocess.run(["cmake", "--install", BUILD_DIR, "--prefix", str(prefix)], capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    site_dir = prefix / site
    assert (site_dir / "pushcert" / "__init__.py").is_file()
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    env["PYTHONPATH"] = str(site_dir)
    code = ("import pushcert; print(pushcert.__file__); "
            f"print(pushcert.stable(pushcert.load_case({os.path.join(CASES_DIR, 'square.json')!r}))['bottom'].empty)")
    p = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env, cwd=tmp_path)
    assert p.returncode == 0, p.stderr
    installed, empty = p.stdout.split()
    assert installed.startswith(str(site_dir)) and empty == "False"

"""The package as installed: its version, its typing marker and stubs, and
the bindings' own rule on unsafe code."""

import re
from importlib import resources
from pathlib import Path

import lvmdo

PYTHON = Path(__file__).resolve().parents[1]


def test_version_is_the_crates_version():
    cargo = (PYTHON / "Cargo.toml").read_text()
    assert lvmdo.__version__ == re.search(r'^version = "([^"]+)"', cargo, re.M).group(1)


def test_the_wheel_carries_its_stubs_and_typing_marker():
    files = {p.name for p in resources.files("lvmdo").iterdir()}
    assert {"__init__.pyi", "py.typed", "openmdao.py"} <= files


def test_the_stubs_declare_every_public_name():
    stubs = (PYTHON / "lvmdo" / "__init__.pyi").read_text()
    for name in lvmdo.__all__:
        assert re.search(rf"^(def|class) {name}\b", stubs, re.M), name


def test_the_bindings_write_no_unsafe_code_of_their_own():
    # pyo3's macros need `unsafe_code` allowed in this crate; nothing else
    # may use it (the crate's Cargo.toml says so).
    source = (PYTHON / "src" / "lib.rs").read_text()
    assert not re.search(r"\bunsafe\b", source)

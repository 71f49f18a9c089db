# SPDX-License-Identifier: Apache-2.0
"""Errors are clay.Error subclasses carrying the CLI's messages and exit statuses: a script
error has its path, line and column; usage, I/O and limit errors come from the same rule
(cli::describeError) as the command line's."""

import os

import pytest

import clay
from clay_support import SRC, cli, example

BAD = os.path.join(SRC, "tests", "data", "bad_scripts")


def bad_script(tmp_path, text, name="bad.model"):
    path = tmp_path / name
    path.write_text(text)
    return str(path)


def test_script_error_has_location_and_the_clis_message(tmp_path):
    path = bad_script(tmp_path, "iso 0.5\nobject Ball\n  component body\n    pont (0,0,0) POV 2 1\n"
                      "  anchor body (0,0,0)\nend\n")
    with pytest.raises(clay.ScriptError) as caught:
        clay.load_model(path)
    e = caught.value
    done = cli("info", path, check=False)
    assert done.returncode == e.exit_code == 1
    assert str(e) == done.stderr.rstrip("\n")  # the whole diagnostic, line and caret
    assert (e.path, e.line, e.column) == (path, 4, 5)
    assert str(e).startswith(f"{path}:4:5: {e.message}")
    assert isinstance(e, clay.InputError) and isinstance(e, clay.Error)


def test_every_bad_script_of_the_suite_raises_as_the_cli_reports(tmp_path):
    scripts = sorted(f for f in os.listdir(BAD) if f.endswith(".model"))
    assert scripts
    for name in scripts:
        path = os.path.join(BAD, name)
        done = cli("info", path, check=False)
        if done.returncode == 0:
            clay.load_model(path)
            continue
        with pytest.raises(clay.Error) as caught:
            clay.load_model(path)
        assert caught.value.exit_code == done.returncode, name
        assert str(caught.value) == done.stderr.rstrip("\n"), name
        if isinstance(caught.value, clay.ScriptError):
            assert caught.value.line > 0 and caught.value.column > 0, name


def test_missing_file_is_an_io_error_and_an_oserror(tmp_path):
    missing = str(tmp_path / "nowhere.model")
    with pytest.raises(clay.IoError) as caught:
        clay.load_model(missing)
    done = cli("info", missing, check=False)
    assert caught.value.exit_code == done.returncode == 3
    assert str(caught.value) == done.stderr.rstrip("\n")
    assert isinstance(caught.value, OSError)


def test_usage_errors_of_commands_carry_the_clis_message(tmp_path):
    model = example("dancer.model")
    out = str(tmp_path / "d.####.vdb")
    with pytest.raises(clay.UsageError) as caught:
        clay.bake(model, voxel=-1, output=out)
    done = cli("bake", model, "--voxel", "-1", "-o", out, check=False)
    assert done.returncode == caught.value.exit_code == 2
    assert str(caught.value) == done.stderr.rstrip("\n")
    assert str(caught.value).startswith("clay bake: --voxel -1")
    with pytest.raises(clay.UsageError) as caught:  # a CLI11 parse error
        clay.run("bake", model, "--no-such-option")
    done = cli("bake", model, "--no-such-option", check=False)
    assert str(caught.value) == done.stderr.rstrip("\n")


def test_limit_errors_are_refused_errors(tmp_path):
    model = example("dancer.model")
    out = str(tmp_path / "d.vdb")
    with pytest.raises(clay.RefusedError) as caught:
        clay.bake(model, voxel=0.25, output=out, max_voxels=1000)
    done = cli("bake", model, "--voxel", "0.25", "-o", out, "--max-voxels", "1000", check=False)
    assert done.returncode == caught.value.exit_code == 4
    assert str(caught.value) == done.stderr.rstrip("\n")
    assert not os.listdir(tmp_path)  # nothing written


def test_animation_script_errors_have_locations(tmp_path):
    anim = tmp_path / "bad.anim"
    anim.write_text("object Dancer\ntimes 1 1\ntranslat waist (0,-1,0)\n")
    with pytest.raises(clay.ScriptError) as caught:
        clay.Animation(example("dancer.model"), anim)
    done = cli("animate", example("dancer.model"), anim, "-o", tmp_path / "c.jsonl", check=False)
    assert str(caught.value) == done.stderr.rstrip("\n")
    assert (caught.value.path, caught.value.line, caught.value.column) == (str(anim), 3, 1)
    with pytest.raises(clay.ScriptError) as caught:
        clay.Animation(example("dancer.model"), example("dancer-jump.anim"),
                       sets=["dampign 0.9"])
    assert caught.value.path == "--set"


def test_python_mistakes_are_python_errors():
    with pytest.raises(TypeError, match="did you mean 'voxel'"):
        clay.bake(example("dancer.model"), voxl=0.5, output="x.vdb")
    with pytest.raises(TypeError, match="missing required argument: model"):
        clay.bake(voxel=0.5, output="x.vdb")
    with pytest.raises(IndexError, match="outside frames"):
        clay.Animation(example("dancer.model"), example("dancer-jump.anim")).scene(10_000)
    with pytest.raises(TypeError):
        clay.load_model(42)


def test_the_package_writes_a_message_once_with_its_program():
    e = clay.UsageError("--fps 0: expected a positive number", program="clay usd")
    assert str(e) == "clay usd: --fps 0: expected a positive number"
    assert e.message == "--fps 0: expected a positive number"
    assert e.exit_code == clay._core.EXIT_STATUS["usage"] == 2
    assert clay.Error("clay: x", message="x", exit_code=3).message == "x"  # as _core raises


def test_the_console_scripts_share_one_guard(capsys):
    from clay._console import run_guarded

    def refuse() -> int:
        raise clay.RefusedError("over the limit", program="clay farm")

    def interrupt() -> int:
        raise KeyboardInterrupt

    def gone() -> int:
        raise clay.IoError("gone")

    def bug() -> int:
        raise ZeroDivisionError

    assert run_guarded("clay farm", refuse) == 4
    assert capsys.readouterr().err == "clay farm: over the limit\n"
    assert run_guarded("clay usd", gone) == 3
    assert capsys.readouterr().err == "clay usd: gone\n"
    assert run_guarded("clay farm", interrupt, say_interrupted=True) == 130
    assert capsys.readouterr().err == "clay farm: interrupted\n"
    assert run_guarded("clay usd", interrupt) == 130
    assert capsys.readouterr().err == ""
    assert run_guarded("clay usd", bug) == 70
    err = capsys.readouterr().err
    assert err.startswith("clay usd: internal error:\nTraceback") and "ZeroDivisionError" in err

"""Bad input through ``shipwave run`` (in-process): exit code 2, a one-paragraph message, no traceback.

The CLI stops with ``SystemExit(2)`` after printing ``shipwave: <SceneError>``
to stderr; nothing is simulated and the output folder is not created.
"""
import pytest

GOOD_DX_LINE = "  dx: 0.005                        # particle spacing"


@pytest.fixture
def case_text(helpers):
    text = helpers.CASE.read_text(encoding="utf-8")
    assert GOOD_DX_LINE in text
    return text


def _line_of(text, needle):
    for i, line in enumerate(text.splitlines(), start=1):
        if needle in line:
            return i
    raise AssertionError(needle)


def _write(tmp_path, text, name="scene.yaml"):
    p = tmp_path / name
    p.write_text(text, encoding="utf-8")
    return p


def _expect_bad_input(helpers, capsys, tmp_path, scene, *extra, file_in_message=True):
    out = tmp_path / "out"
    argv = ["run", str(scene), "--out", str(out), "--quiet", *extra]
    res = helpers.run_cli_capsys(argv, capsys)
    assert res.code == 2, (res.code, res.stderr)
    helpers.assert_no_traceback(res.stdout, res.stderr)
    err = res.stderr
    assert err.startswith("shipwave: "), err
    assert err.count("\n") == 1, f"expected a one-line message, got:\n{err}"
    assert "Fix:" in err
    if file_in_message:
        assert str(scene) in err, err
    assert not out.exists(), "bad input must not create the output folder"
    return err


def test_unknown_key_in_file(helpers, capsys, tmp_path, case_text):
    text = case_text.replace(GOOD_DX_LINE, "  kernal: gaussian\n" + GOOD_DX_LINE)
    scene = _write(tmp_path, text)
    err = _expect_bad_input(helpers, capsys, tmp_path, scene)
    assert "'numerics.kernal'" in err
    assert f"line {_line_of(text, 'kernal:')}" in err
    assert "unknown key" in err
    assert "kernel" in err  # the allowed keys are listed


def test_unknown_top_level_key_in_file(helpers, capsys, tmp_path, case_text):
    text = case_text + "\nsolver_options: {fast: true}\n"
    scene = _write(tmp_path, text)
    err = _expect_bad_input(helpers, capsys, tmp_path, scene)
    assert "'solver_options'" in err
    assert f"line {_line_of(text, 'solver_options')}" in err


@pytest.mark.parametrize("dx", ["0", "0.0", "-0.005"])
def test_dx_not_positive_in_file(helpers, capsys, tmp_path, case_text, dx):
    text = case_text.replace(GOOD_DX_LINE, GOOD_DX_LINE.replace("0.005", dx.ljust(5)))
    scene = _write(tmp_path, text)
    err = _expect_bad_input(helpers, capsys, tmp_path, scene)
    assert "'numerics.dx'" in err
    assert f"line {_line_of(text, '  dx: ')}" in err
    assert "> 0" in err


@pytest.mark.parametrize("dx", ["0", "-0.01"])
def test_dx_not_positive_by_override(helpers, capsys, tmp_path, dx):
    err = _expect_bad_input(helpers, capsys, tmp_path, helpers.CASE, "--set", f"numerics.dx={dx}")
    assert "'numerics.dx'" in err
    assert "override" in err
    assert "> 0" in err


def test_missing_file(helpers, capsys, tmp_path):
    scene = tmp_path / "no_such_scene.yaml"
    err = _expect_bad_input(helpers, capsys, tmp_path, scene)
    assert "does not exist" in err


def test_directory_instead_of_file(helpers, capsys, tmp_path):
    scene = tmp_path / "a_folder.yaml"
    scene.mkdir()
    err = _expect_bad_input(helpers, capsys, tmp_path, scene)
    assert "directory" in err


def test_empty_file(helpers, capsys, tmp_path):
    scene = _write(tmp_path, "# nothing here\n")
    err = _expect_bad_input(helpers, capsys, tmp_path, scene)
    assert "empty" in err


def test_yaml_syntax_error(helpers, capsys, tmp_path, case_text):
    text = case_text.replace("  max: [0.6, 0.02, 0.3]", "  max: [0.6, 0.02, 0.3", 1)
    assert text != case_text
    scene = _write(tmp_path, text)
    err = _expect_bad_input(helpers, capsys, tmp_path, scene)
    assert "YAML syntax error" in err
    assert "line " in err and "column " in err


def test_yaml_tab_indentation(helpers, capsys, tmp_path, case_text):
    text = case_text.replace(GOOD_DX_LINE, "\t" + GOOD_DX_LINE.lstrip())
    scene = _write(tmp_path, text)
    err = _expect_bad_input(helpers, capsys, tmp_path, scene)
    assert "tab" in err


def test_duplicate_key(helpers, capsys, tmp_path, case_text):
    text = case_text.replace(GOOD_DX_LINE, GOOD_DX_LINE + "\n  dx: 0.01")
    scene = _write(tmp_path, text)
    err = _expect_bad_input(helpers, capsys, tmp_path, scene)
    assert "'numerics.dx'" in err and "twice" in err


@pytest.mark.parametrize("key, reported", [
    ("numerics.foo", "'numerics.foo'"),
    ("bogus.x", "'bogus'"),
    ("run.t_endd", "'run.t_endd'"),
])
def test_set_unknown_key(helpers, capsys, tmp_path, key, reported):
    err = _expect_bad_input(helpers, capsys, tmp_path, helpers.CASE, "--set", f"{key}=1")
    assert reported in err
    assert f"override '{key}'" in err
    assert "unknown key" in err


def test_set_into_a_number(helpers, capsys, tmp_path):
    err = _expect_bad_input(helpers, capsys, tmp_path, helpers.CASE, "--set", "numerics.dx.value=1")
    assert "'numerics.dx.value'" in err


def test_set_list_index_out_of_range(helpers, capsys, tmp_path):
    err = _expect_bad_input(helpers, capsys, tmp_path, helpers.CASE, "--set", "fluid.3.box.min=[0,0,0]")
    assert "'fluid.3.box.min'" in err
    assert "item 3 does not exist" in err


def test_set_without_equals(helpers, capsys, tmp_path):
    # not tied to the scene file: the message names the command line and the argument
    err = _expect_bad_input(helpers, capsys, tmp_path, helpers.CASE, "--set", "numerics.cfl",
                            file_in_message=False)
    assert "Command line" in err
    assert "'numerics.cfl'" in err
    assert "key=value" in err


def test_set_value_not_yaml(helpers, capsys, tmp_path):
    err = _expect_bad_input(helpers, capsys, tmp_path, helpers.CASE, "--set", "physics.gravity=[0,0",
                            file_in_message=False)
    assert "'physics.gravity'" in err
    assert "not valid YAML" in err


def test_set_wrong_type(helpers, capsys, tmp_path):
    err = _expect_bad_input(helpers, capsys, tmp_path, helpers.CASE, "--set", "numerics.kernel=cubic")
    assert "'numerics.kernel'" in err
    assert "gaussian" in err


@pytest.mark.parametrize("scale", ["0", "-1", "nan", "inf"])
def test_bad_scale(helpers, capsys, tmp_path, scale):
    err = _expect_bad_input(helpers, capsys, tmp_path, helpers.CASE, "--scale", scale)
    assert "option 'scale'" in err
    assert "> 0" in err


def test_scale_too_coarse_for_the_fluid_block(helpers, capsys, tmp_path):
    # dx = 0.005 * 5 = 0.025 m is thicker than the 0.02 m wide quasi-2D block
    err = _expect_bad_input(helpers, capsys, tmp_path, helpers.CASE, "--scale", "5")
    assert "'fluid[0].box'" in err
    assert "--scale 5" in err


@pytest.mark.parametrize("t_end", ["0", "-1", "nan"])
def test_bad_t_end(helpers, capsys, tmp_path, t_end):
    err = _expect_bad_input(helpers, capsys, tmp_path, helpers.CASE, "--t-end", t_end)
    assert "'run.t_end'" in err


def test_argparse_errors_exit_2(helpers, capsys, tmp_path):
    res = helpers.run_cli_capsys(["run", str(helpers.CASE), "--out", str(tmp_path / "o"),
                                  "--scale", "two"], capsys)
    assert res.code == 2
    helpers.assert_no_traceback(res.stderr)
    assert "--scale" in res.stderr and "invalid float value" in res.stderr
    res = helpers.run_cli_capsys(["run", str(helpers.CASE)], capsys)  # --out is required
    assert res.code == 2 and "--out" in res.stderr
    helpers.assert_no_traceback(res.stderr)


def test_out_is_an_existing_file(helpers, capsys, tmp_path):
    out = tmp_path / "not_a_folder"
    out.write_text("precious\n")
    argv = helpers.quick_run_args(out, 0.03)
    try:
        res = helpers.run_cli_capsys(argv, capsys)
    finally:
        assert out.read_text() == "precious\n"  # never clobbered
    assert res.code == 2, res
    helpers.assert_no_traceback(res.stderr)
    assert str(out) in res.stderr

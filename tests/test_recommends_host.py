"""A host where Octave came with its recommends: a Java runtime where Octave looks for one,
and gnuplot. The Java cases of the hostile corpus get their declared verdicts there, and
neither Java nor a graphics toolkit reaches the child, as on a host without them.

A plain `apt-get install octave` brings Debian's default-jre-headless, which puts a Java
runtime at /usr/lib/jvm/default-java, Octave's compiled-in lookup path, and gnuplot, which
Octave offers as a graphics toolkit when it finds it on PATH; with
`--no-install-recommends` there is neither. The host is made, not found:
tests/recommends_host.py binds a Java runtime of this machine there and puts a gnuplot in
/usr/bin, in a private mount namespace. Octave itself, outside the sandbox, must then start
the Java virtual machine and offer gnuplot (the host really has them),
and under the sandbox the corpus's Java cases (tests/test_sandbox_corpus.py, every layer
set this host offers) and the check that no Java runtime reaches the child
(tests/test_octave_sandbox.py) must pass there. Under the container set, the Java cases
run on a container-like host whose image has a Java runtime where Octave looks
(tests/test_container_host.py: containerlike.py --java, its /usr/lib/jvm root-only as an
image's setup leaves it).
"""
from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import inner_pytest
import recommends_host
import pytest
from hostile import CASES

from grader.sandbox.policy import octave_cli

TESTS = Path(__file__).resolve().parent
JAVA_CASES = [c for c in CASES if c.startswith("matlab_java")]
HOMES = recommends_host.java_homes()

pytestmark = [
    pytest.mark.skipif(os.geteuid() != 0 or sys.platform != "linux",
                       reason="a host with Java is made in a private mount namespace, which needs root"),
    pytest.mark.skipif(octave_cli() is None, reason="GNU Octave is not installed"),
    pytest.mark.skipif(not HOMES, reason="no Java runtime on this machine to place at Octave's lookup path "
                       "(.ci/install installs default-jre-headless where there is none)"),
]

WHAT_OCTAVE_HAS = r"""
try
  printf('java %s\n', javaMethod('getProperty', 'java.lang.System', 'java.version'));
catch err
  printf('no java: %s\n', err.message);
end
printf('toolkits %s\n', strjoin(available_graphics_toolkits(), ' '));
"""


def _in_recommends_host(*command: str, timeout: float = 120.0) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, str(TESTS / "recommends_host.py"), HOMES[0], "--", *command],
                          capture_output=True, text=True, timeout=timeout)


def test_octave_outside_the_sandbox_starts_java_and_offers_gnuplot_on_this_host(tmp_path):
    script = tmp_path / "what.m"
    script.write_text(WHAT_OCTAVE_HAS)
    r = _in_recommends_host(octave_cli(), "--norc", "--silent", "--no-window-system", str(script))
    lines = r.stdout.splitlines()
    assert lines[:1] and lines[0].startswith("java ") and lines[1] == "toolkits gnuplot", (r.stdout, r.stderr)


@pytest.fixture(scope="module")
def inner(tmp_path_factory):
    exchange = tmp_path_factory.mktemp("exchange")
    launcher = [sys.executable, str(TESTS / "recommends_host.py"), HOMES[0], "--"]
    return inner_pytest.run(launcher, exchange, str(exchange), [
        "tests/test_sandbox_corpus.py", "-k", " or ".join(JAVA_CASES) + " or hosts_java",
        "tests/test_octave_sandbox.py"], timeout=600)


@pytest.mark.parametrize("layer_set", ["bwrap", "landlock"])
@pytest.mark.parametrize("case", JAVA_CASES)
def test_the_java_case_gets_its_verdict_on_a_host_with_java(inner, case, layer_set):
    inner_pytest.passed(inner, f"test_sandbox_corpus::test_hostile_case[{layer_set}-{case}]", "on a host with Java")


@pytest.mark.parametrize("layer", ["bwrap", "landlock_seccomp"])
def test_neither_java_nor_a_graphics_toolkit_reaches_the_child_on_this_host(inner, layer):
    inner_pytest.passed(inner, "test_octave_sandbox::test_the_hosts_java_gnuplot_other_packages_and_blas_choice_"
                        f"do_not_reach_the_child[{layer}]", "on a host with Octave's recommends")


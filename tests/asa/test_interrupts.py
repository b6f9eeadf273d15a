"""children_spared: SIGINT blocked while worker processes start, and not lost."""

import signal
import subprocess
import sys
import textwrap

import pytest

from asa.interrupts import children_spared

pytestmark = pytest.mark.skipif(
    not hasattr(signal, "pthread_sigmask"), reason="no signal masks on this platform"
)


def _blocked() -> set:
    return signal.pthread_sigmask(signal.SIG_BLOCK, set())


def test_a_process_started_inside_has_sigint_blocked_and_this_thread_not_after():
    code = (
        "import signal; "
        "print(int(signal.SIGINT in signal.pthread_sigmask(signal.SIG_BLOCK, set())))"
    )
    with children_spared():
        inside = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    outside = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert (inside.stdout.strip(), outside.stdout.strip()) == ("1", "0")
    assert signal.SIGINT not in _blocked()


def test_a_ctrl_c_inside_is_raised_as_the_block_ends():
    # In a process of one thread: with others (a test's server) one of them takes the
    # signal at once, as the docstring says, and the interrupt is raised inside the block.
    code = textwrap.dedent(
        """
        import os, signal
        from asa.interrupts import children_spared
        reached = False
        try:
            with children_spared():
                os.kill(os.getpid(), signal.SIGINT)
                reached = True
        except KeyboardInterrupt:
            print("after" if reached else "inside")
        print(signal.SIGINT in signal.pthread_sigmask(signal.SIG_BLOCK, set()))
        """
    )
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert done.stdout.split() == ["after", "False"], done.stderr


def test_an_error_inside_still_unblocks():
    with pytest.raises(ValueError), children_spared():
        raise ValueError("inside")
    assert signal.SIGINT not in _blocked()

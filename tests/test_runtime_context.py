"""The runtime's headless GL context."""

import pytest

from fxc.runtime.context import ContextError, create_context


def test_egl_context_is_the_default_and_works():
    ctx = create_context()
    assert ctx.version_code >= 330
    ctx.release()


def test_unknown_backend_is_a_clear_error():
    with pytest.raises(ContextError, match="unknown GL backend 'vulkan'; choose one of egl, x11, default"):
        create_context("vulkan")

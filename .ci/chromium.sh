#!/usr/bin/env bash
# Debian's headless-capable Chromium for the live-view tests (tests/test_live_view.py), driven by
# playwright's Python package through executable_path=/usr/bin/chromium. Playwright's own browser
# download (`playwright install`) is never used: it cannot work offline.
set -euo pipefail
if ! command -v chromium >/dev/null; then
    SUDO=$([ "$(id -u)" = 0 ] && echo "" || echo sudo)
    $SUDO apt-get update -q >/dev/null
    $SUDO apt-get install -y -q --no-install-recommends chromium >/dev/null
fi
chromium --version

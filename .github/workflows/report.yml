# Builds the full report in a Debian 12 container and publishes build/report as an artifact.
name: report
on:
  push:
    branches: [main]
  workflow_dispatch:
jobs:
  report:
    runs-on: ubuntu-latest
    container: debian:12
    timeout-minutes: 120
    steps:
      - name: Tools the checkout needs
        run: apt-get update && apt-get install -y --no-install-recommends git ca-certificates
      - uses: actions/checkout@v4
      - name: Tests, then the quick report checked like a reader would
        run: |
          git config --global --add safe.directory "$GITHUB_WORKSPACE"
          bash .ci/run
      - name: The full report
        run: make report
      - name: Check the full report
        run: scripts/check-report build/report
      - name: The figure lint over the full report's figures
        run: scripts/lint-figures build/out
      - uses: actions/upload-artifact@v4
        if: always()
        with:
          name: magpend-report
          path: build/report
          if-no-files-found: error

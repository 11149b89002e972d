# Builds the full report in a Debian 12 container and publishes build/report as an artifact,
# with what changed against the last published report (magpend compare) beside it.
name: report
on:
  push:
    branches: [main]
  workflow_dispatch:
permissions:
  contents: read
  actions: read  # to find and download the last published report
jobs:
  report:
    runs-on: ubuntu-latest
    container: debian:12
    timeout-minutes: 120
    steps:
      - name: Tools the checkout needs
        run: apt-get update && apt-get install -y --no-install-recommends git ca-certificates curl jq
      - uses: actions/checkout@v4
      - name: Tests, then the quick report checked like a reader would
        run: |
          git config --global --add safe.directory "$GITHUB_WORKSPACE"
          bash .ci/run
      - name: The full report
        run: make report
      - name: Check the full report
        run: scripts/check-report build/report && scripts/check-accessibility build/report
      - name: The figure lint over the full report's figures
        run: scripts/lint-figures build/out
      - name: Find the last published report
        id: previous
        env:
          GH_TOKEN: ${{ github.token }}
        run: |
          run_id=$(curl -fsSL -H "Authorization: Bearer $GH_TOKEN" \
            "$GITHUB_API_URL/repos/$GITHUB_REPOSITORY/actions/workflows/report.yml/runs?branch=main&status=success&per_page=1" \
            | jq -r '.workflow_runs[0].id // empty')
          echo "run_id=$run_id" >>"$GITHUB_OUTPUT"
          echo "last published report: run ${run_id:-none}"
      - uses: actions/download-artifact@v4
        if: steps.previous.outputs.run_id != ''
        continue-on-error: true  # an expired artifact: no comparison, the report still publishes
        with:
          name: magpend-report
          path: previous-report
          run-id: ${{ steps.previous.outputs.run_id }}
          github-token: ${{ github.token }}
      - name: What changed against the last published report
        if: hashFiles('previous-report/manifest.json') != ''
        run: |
          # Exit 1 means "something changed beyond tolerance": a finding, not a failure.
          mkdir -p build/report/compare
          build/magpend compare previous-report build/report --diff build/report/compare \
            | tee build/report/compare/summary.txt || [ "${PIPESTATUS[0]}" -eq 1 ]
        shell: bash
      - uses: actions/upload-artifact@v4
        if: always()
        with:
          name: magpend-report
          path: build/report
          if-no-files-found: error

# versor check in a GitHub Actions job of any repository with scenes and
# goldens (docs/regression-testing.md, "In CI"):
#
#   jobs:
#     renders:
#       runs-on: ubuntu-latest
#       container: debian:12        # the Mesa the goldens were made with
#       steps:
#         - uses: actions/checkout@v4
#         - uses: OWNER/versor@v0.1.0
#           with: { scenes: scenes/, golden-root: tests/golden }
#
# It installs versor (the .deb the release attaches, or a build of the
# action's own source), runs `versor check` with the job summary and one
# annotation per failing scene, uploads the report as an artifact, and fails
# the job with check's exit status (1 frames differ, 2 bad input, 3 the system
# failed). The inputs reach the scripts through env, never pasted into them, so
# a scene path cannot inject shell. tests/action runs these steps here.
name: versor check
description: Render scenes with versor and compare them with their goldens; summary, annotations and an HTML report
branding:
  icon: rotate-cw
  color: blue
inputs:
  scenes:
    description: Scene files or folders to check, separated by spaces (a folder is checked as a suite)
    default: scenes/
  golden-root:
    description: The folder holding one golden folder per scene (tests/golden/<scene>/)
    default: tests/golden
  report:
    description: Where the HTML report, junit.xml and summary.md are written
    default: versor-report
  args:
    description: More options for versor check, separated by spaces (--backend osmesa, --jobs 2, ...)
    default: ""
  install:
    description: "release: the .deb of a versor release (apt-get installs its Depends); build: build the action's own source; none: versor is on the PATH already"
    default: release
  version:
    description: The release whose .deb is installed (0.1.0); empty takes the version of the action's ref (v0.1.0)
    default: ""
  deb:
    description: A .deb to install instead, a path in the workspace or a URL
    default: ""
  artifact-name:
    description: The name of the uploaded report artifact
    default: versor-report
outputs:
  exit-code:
    description: versor check's exit status
    value: ${{ steps.check.outputs.exit-code }}
  report:
    description: The report folder
    value: ${{ steps.check.outputs.report }}
runs:
  using: composite
  steps:
    - name: Install versor
      shell: bash
      env:
        VERSOR_INSTALL: ${{ inputs.install }}
        VERSOR_VERSION: ${{ inputs.version }}
        VERSOR_DEB: ${{ inputs.deb }}
        VERSOR_ACTION_PATH: ${{ github.action_path }}
        VERSOR_ACTION_REPOSITORY: ${{ github.action_repository }}
        VERSOR_ACTION_REF: ${{ github.action_ref }}
        VERSOR_TEMP: ${{ runner.temp }}
      run: |
        fail() { echo "::error title=versor action::$*"; exit 2; }
        sudo=""
        if [ "$(id -u)" != 0 ]; then sudo=sudo; fi
        case "$VERSOR_INSTALL" in
          none)
            ;;
          release)
            deb=$VERSOR_DEB
            if [ -z "$deb" ]; then
              version=${VERSOR_VERSION:-${VERSOR_ACTION_REF#v}}
              [[ "$version" =~ ^[0-9]+\.[0-9]+\.[0-9]+$ ]] ||
                fail "install: release needs a version such as 0.1.0 (input version, or the action used at a tag v0.1.0), found '$version'"
              # github.action_repository reaches a composite action's steps through env: only,
              # and not on every runner (actions/runner#2473): then deb: says where the package is.
              [ -n "$VERSOR_ACTION_REPOSITORY" ] ||
                fail "install: release does not know the action's repository here; give deb: (the .deb's URL or path)"
              deb="https://github.com/$VERSOR_ACTION_REPOSITORY/releases/download/v$version/versor_${version}_amd64.deb"
            fi
            $sudo apt-get update -q
            case "$deb" in
              *://*)
                # A bare debian:12 container has no curl.
                command -v curl >/dev/null ||
                  $sudo env DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends curl ca-certificates
                echo "versor: downloading $deb"
                curl -fsSL --retry 3 -o "$VERSOR_TEMP/versor.deb" "$deb" || fail "could not download $deb"
                deb="$VERSOR_TEMP/versor.deb" ;;
              *)
                [ -f "$deb" ] || fail "deb: no file $deb"
                deb=$(realpath "$deb") ;;
            esac
            # apt-get, not dpkg -i, so that the package's Depends are installed too.
            $sudo env DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends "$deb" ;;
          build)
            build="$VERSOR_TEMP/versor-build"
            $sudo apt-get update -q
            sed -e 's/#.*//' "$VERSOR_ACTION_PATH/scripts/deps/build.txt" "$VERSOR_ACTION_PATH/scripts/deps/images.txt" |
              xargs $sudo env DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends
            cmake -S "$VERSOR_ACTION_PATH" -B "$build" -DCMAKE_BUILD_TYPE=Release -DVERSOR_BUILD_TESTS=OFF \
              -DVERSOR_BUILD_BENCH=OFF -DVERSOR_INSTALL=OFF
            cmake --build "$build" -j "$(nproc)" --target versor versor_imaging_plugin
            # The command finds its plugin at ../lib/versor/ from its own folder, in a build tree as installed.
            echo "$build/bin" >> "$GITHUB_PATH"
            export PATH="$build/bin:$PATH" ;;
          *)
            fail "install: expected release, build or none, found '$VERSOR_INSTALL'" ;;
        esac
        command -v versor >/dev/null || fail "install: $VERSOR_INSTALL left no versor on the PATH"
        versor --version
    - name: versor check
      id: check
      shell: bash
      env:
        VERSOR_SCENES: ${{ inputs.scenes }}
        VERSOR_GOLDEN_ROOT: ${{ inputs.golden-root }}
        VERSOR_REPORT: ${{ inputs.report }}
        VERSOR_ARGS: ${{ inputs.args }}
      run: |
        read -ra scenes <<<"$VERSOR_SCENES"
        read -ra args <<<"$VERSOR_ARGS"
        # GITHUB_ACTIONS=true: check appends its summary to $GITHUB_STEP_SUMMARY
        # and prints an ::error annotation on each failing scene's file.
        code=0
        versor check "${scenes[@]}" --golden-root "$VERSOR_GOLDEN_ROOT" --report "$VERSOR_REPORT" \
          --summary "$VERSOR_REPORT/summary.md" "${args[@]}" || code=$?
        echo "exit-code=$code" >> "$GITHUB_OUTPUT"
        echo "report=$VERSOR_REPORT" >> "$GITHUB_OUTPUT"
    - name: Upload the report
      if: always() && steps.check.outputs.report != ''
      uses: actions/upload-artifact@v4
      with:
        name: ${{ inputs.artifact-name }}
        path: ${{ steps.check.outputs.report }}
        if-no-files-found: warn
    - name: Fail when the check failed
      if: always() && steps.check.outputs.exit-code != ''
      shell: bash
      env:
        VERSOR_EXIT: ${{ steps.check.outputs.exit-code }}
      run: |
        case "$VERSOR_EXIT" in
          0) echo "versor check: every scene passes" ;;
          1) echo "versor check: frames differ from their goldens (see the summary and the report artifact)"; exit 1 ;;
          2) echo "versor check: bad input (a scene, a golden folder or an option)"; exit 2 ;;
          *) echo "versor check: the system failed (exit $VERSOR_EXIT)"; exit "$VERSOR_EXIT" ;;
        esac

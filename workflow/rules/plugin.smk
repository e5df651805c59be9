# Rules of the plugin stage: the lubricate/stf LAMMPS plugin (pair lubricate/stf, fix drag/stf,
# compute overlap/stf).
# Every LAMMPS rule that uses the plugin declares PLUGIN_SO (common.smk) as an input.


rule build_plugin:
    input:
        sources=[
            str(ROOT / "plugins" / "lubricate_stf" / name)
            for name in (
                "CMakeLists.txt",
                "compute_overlap_stf.cpp",
                "compute_overlap_stf.h",
                "fix_drag_stf.cpp",
                "fix_drag_stf.h",
                "lammpsplugin_abi.h",
                "lubricate_stf_plugin.cpp",
                "pair_lubricate_stf.cpp",
                "pair_lubricate_stf.h",
            )
        ],
        helper=str(ROOT / "workflow" / "stf" / "plugin_build.py"),
    output:
        so=PLUGIN_SO,
    log:
        "logs/plugin/build_plugin.log",
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    script:
        "../scripts/plugin_build.py"

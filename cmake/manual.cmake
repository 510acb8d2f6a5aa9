# The man page and shell completion, written at build time by the freshly built
# ocmb from its own command line (ocmb man, ocmb completion SHELL: src/cli/cmd_man.cpp,
# cmd_completion.cpp), and installed where man, bash, zsh and fish look. Part of
# a full build (ALL), not of `--target ocmb`, which the first command builds.
# The manual's pages (docs/*.md, their pictures, README.md, CHANGELOG.md) are installed
# as they are into share/doc/ocmb, where messages and the man page point (docs/PAGE.md);
# the site of the manual (mkdocs.yml) is scripts/docs's, not the build's.
if(NOT OCMB_BUILD_CLI)
  return()
endif()
set(OCMB_MAN_PAGE ${PROJECT_BINARY_DIR}/ocmb.1)
set(OCMB_COMPLETIONS ${PROJECT_BINARY_DIR}/completions)
add_custom_command(OUTPUT ${OCMB_MAN_PAGE} ${OCMB_COMPLETIONS}/ocmb.bash ${OCMB_COMPLETIONS}/_ocmb
                          ${OCMB_COMPLETIONS}/ocmb.fish
  COMMAND ${CMAKE_COMMAND} -E make_directory ${OCMB_COMPLETIONS}
  COMMAND $<TARGET_FILE:ocmb> man -o ${OCMB_MAN_PAGE}
  COMMAND $<TARGET_FILE:ocmb> completion bash > ${OCMB_COMPLETIONS}/ocmb.bash
  COMMAND $<TARGET_FILE:ocmb> completion zsh > ${OCMB_COMPLETIONS}/_ocmb
  COMMAND $<TARGET_FILE:ocmb> completion fish > ${OCMB_COMPLETIONS}/ocmb.fish
  DEPENDS ocmb
  COMMENT "Writing the man page and shell completion from ocmb's command line"
  VERBATIM)
add_custom_target(ocmb_manual ALL DEPENDS ${OCMB_MAN_PAGE} ${OCMB_COMPLETIONS}/ocmb.bash)
install(FILES ${OCMB_MAN_PAGE} OPTIONAL DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
install(FILES ${OCMB_COMPLETIONS}/ocmb.bash OPTIONAL DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions
        RENAME ocmb)
install(FILES ${OCMB_COMPLETIONS}/_ocmb OPTIONAL DESTINATION ${CMAKE_INSTALL_DATADIR}/zsh/site-functions)
install(FILES ${OCMB_COMPLETIONS}/ocmb.fish OPTIONAL DESTINATION ${CMAKE_INSTALL_DATADIR}/fish/vendor_completions.d)
install(FILES README.md CHANGELOG.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY docs DESTINATION ${CMAKE_INSTALL_DOCDIR} PATTERN make-pictures EXCLUDE)

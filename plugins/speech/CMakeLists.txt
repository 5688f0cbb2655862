# Speech (docs/speech.md): espeak-ng text to voice and phonemes, visemes,
# coarticulation, and the plug-in that plays them on the face.
pkg_check_modules(ESPEAK REQUIRED IMPORTED_TARGET espeak-ng)
find_package(SDL2 REQUIRED)

# The plain, testable pieces (no runtime, no SDL, no GL).
add_library(facsrig_speech STATIC
  espeak_synth.cpp viseme_table.cpp coarticulation.cpp speech_clip.cpp speech_player.cpp speech_worker.cpp say_command.cpp wav_file.cpp)
target_include_directories(facsrig_speech PUBLIC ${FACSRIG_INCLUDE_ROOTS})
target_link_libraries(facsrig_speech PUBLIC facsrig_core Threads::Threads PRIVATE PkgConfig::ESPEAK)

facsrig_plugin(speech SOURCES speech_plugin.cpp audio_out.cpp LIBS facsrig_speech SDL2::SDL2)

# `facsrig render --say`: offline frames, WAV and video (linked by the app).
add_library(facsrig_speech_render STATIC speech_render.cpp speech_media.cpp timeline_say.cpp timeline_speech_render.cpp)
target_link_libraries(facsrig_speech_render PUBLIC facsrig_speech facsrig_runtime facsrig_render_offscreen facsrig_session)

if(FACSRIG_TESTS)
  facsrig_test(speech_tests SOURCES viseme_table_test.cpp coarticulation_test.cpp espeak_synth_test.cpp
               LIBS facsrig_speech)
  facsrig_test(speech_plugin_tests SOURCES speech_plugin_test.cpp LIBS facsrig_plugin_speech ENV SDL_AUDIODRIVER=dummy)
  facsrig_test(speech_osc_tests SOURCES speech_osc_test.cpp LIBS facsrig_plugin_speech facsrig_plugin_osc)
  facsrig_test(speech_lip_tests SOURCES speech_lip_test.cpp lip_gap.cpp LIBS facsrig_speech facsrig_render facsrig_runtime
               ENV "ASAN_OPTIONS=detect_leaks=0")
  facsrig_test(speech_timeline_tests SOURCES timeline_say_test.cpp lip_gap.cpp LIBS facsrig_speech_render
               ENV "ASAN_OPTIONS=detect_leaks=0")
  facsrig_test(speech_render_tests BINARY SOURCES speech_render_test.cpp speech_timeline_render_test.cpp LIBS facsrig_speech
               ENV "ASAN_OPTIONS=detect_leaks=0")
endif()

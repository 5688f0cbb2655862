# Tiles labelled renders into one PNG (docs/images/*): see tools/contact-sheet.sh.
add_executable(contact-sheet contact_sheet.cpp)
target_link_libraries(contact-sheet PRIVATE facsrig_image facsrig_core)

// The page template of the 3-D view: view_page.html, compiled in by cmake/embed_text.cmake so
// that safeplan needs no data file at run time. It holds __SAFEMOTION_TITLE__ and
// __SAFEMOTION_SCENE__ once each, for view_html (view.hpp) to fill in.
#pragma once

#include <string_view>

namespace safemotion::experiments {

std::string_view view_page_template();

}  // namespace safemotion::experiments

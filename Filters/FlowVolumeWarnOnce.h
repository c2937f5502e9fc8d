// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file FlowVolumeWarnOnce.h
 * @brief A warning said once per kind while the settings stay the same.
 *
 * A widget drag with auto-apply runs the filter at every move: the same
 * warning (say, about inverted tetrahedra, with other numbers) must not pop
 * up each time. A warning's kind is its text with every number replaced by
 * '#'; a kind is said once until the settings (a string the caller makes of
 * everything but the seed's placement) change. Not wrapped.
 */
#ifndef FlowVolumeWarnOnce_h
#define FlowVolumeWarnOnce_h

#include <cctype>
#include <set>
#include <string>

namespace flowvolumes
{

class WarnOnce
{
public:
  /// Forget the kinds said when settings differ from the last run's.
  void Rearm(const std::string& settings)
  {
    if (settings != this->Settings)
    {
      this->Said.clear();
      this->Settings = settings;
    }
  }

  /// True the first time a warning of this kind is asked about.
  bool First(const std::string& text)
  {
    std::string kind;
    for (std::size_t i = 0; i < text.size(); ++i)
    {
      const bool digit = std::isdigit(static_cast<unsigned char>(text[i])) != 0;
      if (!digit)
      {
        kind += text[i];
      }
      else if (i == 0 || !std::isdigit(static_cast<unsigned char>(text[i - 1])))
      {
        kind += '#';
      }
    }
    return this->Said.insert(kind).second;
  }

  /// How many kinds were said since the settings last changed.
  std::size_t Count() const { return this->Said.size(); }

private:
  std::set<std::string> Said;
  std::string Settings;
};

} // namespace flowvolumes

#endif

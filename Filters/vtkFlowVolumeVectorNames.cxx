// SPDX-License-Identifier: BSD-3-Clause
#include "vtkFlowVolumeVectorNames.h"

#include <vtkObjectFactory.h>

#include <cctype>
#include <vector>

vtkStandardNewMacro(vtkFlowVolumeVectorNames);

namespace
{
/// The words of name, lower case (see the class description).
std::vector<std::string> Words(const char* name)
{
  std::vector<std::string> words;
  std::string word;
  char previous = 0;
  for (const char* c = name; c && *c; ++c)
  {
    const unsigned char ch = static_cast<unsigned char>(*c);
    const bool alnum = std::isalnum(ch) != 0;
    const bool split =
      !alnum || (std::isupper(ch) && std::islower(static_cast<unsigned char>(previous)));
    if (split && !word.empty())
    {
      words.push_back(word);
      word.clear();
    }
    if (alnum)
    {
      word += static_cast<char>(std::tolower(ch));
    }
    previous = *c;
  }
  if (!word.empty())
  {
    words.push_back(word);
  }
  return words;
}

struct Other
{
  const char* Word;
  const char* What;
};

/// Words that name another quantity than a velocity, and what it is.
const Other OtherWords[] = { { "momentum", "a momentum" }, { "mom", "a momentum" },
  { "rho", "a momentum (density times velocity)" },
  { "rhou", "a momentum (density times velocity)" },
  { "rhouvw", "a momentum (density times velocity)" }, { "normal", "normals" },
  { "normals", "normals" }, { "vorticity", "a vorticity" }, { "curl", "a curl (vorticity)" },
  { "gradient", "a gradient" }, { "gradients", "a gradient" }, { "grad", "a gradient" },
  { "displacement", "a displacement" }, { "displacements", "a displacement" },
  { "disp", "a displacement" }, { "force", "a force" }, { "forces", "a force" },
  { "traction", "a traction" }, { "stress", "a stress" }, { "acceleration", "an acceleration" },
  { "accel", "an acceleration" }, { "tangent", "tangents" }, { "tangents", "tangents" },
  { "coordinates", "coordinates" }, { "coords", "coordinates" }, { "position", "positions" },
  { "positions", "positions" }, { "tcoords", "texture coordinates" },
  { "texture", "texture coordinates" } };

const char* VelocityWords[] = { "velocity", "velocities", "vel", "velo", "veloc", "uvw", "wind" };
const char* Qualifiers[] = { "mean", "avg", "average", "ave", "inst", "cell", "point", "node" };

template <typename T, std::size_t N>
bool Among(const std::string& w, const T (&list)[N])
{
  for (const T& x : list)
  {
    if (w == x)
    {
      return true;
    }
  }
  return false;
}

/// The NOT_VELOCITY word of words; nullptr when none.
const Other* OtherWord(const std::vector<std::string>& words)
{
  for (const std::string& w : words)
  {
    for (const Other& o : OtherWords)
    {
      if (w == o.Word)
      {
        return &o;
      }
    }
  }
  return nullptr;
}
} // namespace

//------------------------------------------------------------------------------
int vtkFlowVolumeVectorNames::Classify(const char* name)
{
  const std::vector<std::string> words = Words(name);
  if (OtherWord(words))
  {
    return NOT_VELOCITY;
  }
  for (const std::string& w : words)
  {
    if (Among(w, VelocityWords))
    {
      return VELOCITY;
    }
  }
  if (!words.empty() && (words[0] == "u" || words[0] == "v"))
  {
    bool qualified = true;
    for (std::size_t i = 1; i < words.size(); ++i)
    {
      qualified = qualified && Among(words[i], Qualifiers);
    }
    if (qualified)
    {
      return VELOCITY;
    }
  }
  return NEUTRAL;
}

//------------------------------------------------------------------------------
std::string vtkFlowVolumeVectorNames::Describe(const char* name)
{
  const Other* o = OtherWord(Words(name));
  return o ? o->What : std::string();
}

//------------------------------------------------------------------------------
void vtkFlowVolumeVectorNames::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}

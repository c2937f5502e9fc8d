// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file FlowVolumeTestMessages.h
 * @brief The error and warning observer of the C++ and rendering tests.
 */
#ifndef FlowVolumeTestMessages_h
#define FlowVolumeTestMessages_h

#include <vtkCommand.h>
#include <vtkObject.h>

#include <string>

namespace fvtest
{

/**
 * Counts the error and warning events of the objects it watches. Text is the
 * last message, All every message since the last Reset, one per line.
 */
class Messages : public vtkCommand
{
public:
  /// A new observer with no messages.
  static Messages* New() { return new Messages; }

  /// Counts the event (ErrorEvent, else a warning) and keeps its text.
  void Execute(vtkObject*, unsigned long event, void* data) override
  {
    (event == vtkCommand::ErrorEvent ? this->Errors : this->Warnings)++;
    this->Text = data ? static_cast<const char*>(data) : "";
    this->All += this->Text + "\n";
  }

  /// Observes the error and warning events of `o`.
  void Watch(vtkObject* o)
  {
    o->AddObserver(vtkCommand::ErrorEvent, this);
    o->AddObserver(vtkCommand::WarningEvent, this);
  }

  /// Forgets the counts and the texts.
  void Reset()
  {
    this->Errors = this->Warnings = 0;
    this->Text.clear();
    this->All.clear();
  }

  /// Error events since the last Reset (default 0).
  int Errors = 0;
  /// Warning events since the last Reset (default 0).
  int Warnings = 0;
  /// The text of the last message (default empty).
  std::string Text;
  /// Every message since the last Reset, each followed by a newline (default empty).
  std::string All;
};

} // namespace fvtest

#endif

labelled:
- file: pinpad_task00_seed000020.bag
  task: 0
- file: pinpad_task00_seed000081.bag
  task: 0
- file: pinpad_task01_seed000101.bag
  task: 1
- file: pinpad_task01_seed000164.bag
  task: 1
- file: pinpad_task02_seed000244.bag
  task: 2
- file: pinpad_task02_seed000263.bag
  task: 2
- file: pinpad_task03_seed000311.bag
  task: 3
- file: pinpad_task03_seed000331.bag
  task: 3
- file: pinpad_task04_seed000440.bag
  task: 4
- file: pinpad_task04_seed000479.bag
  task: 4
- file: pinpad_task06_seed000605.bag
  task: 6
- file: pinpad_task06_seed000691.bag
  task: 6
- file: pinpad_task07_seed000744.bag
  task: 7
- file: pinpad_task07_seed000791.bag
  task: 7
- file: pinpad_task08_seed000806.bag
  task: 8
- file: pinpad_task08_seed000840.bag
  task: 8
- file: pinpad_task09_seed000912.bag
  task: 9
- file: pinpad_task09_seed000943.bag
  task: 9
- file: pinpad_task10_seed001035.bag
  task: 10
- file: pinpad_task10_seed001044.bag
  task: 10
- file: pinpad_task12_seed001223.bag
  task: 12
- file: pinpad_task12_seed001288.bag
  task: 12
- file: pinpad_task13_seed001335.bag
  task: 13
- file: pinpad_task13_seed001348.bag
  task: 13
- file: pinpad_task14_seed001454.bag
  task: 14
- file: pinpad_task14_seed001480.bag
  task: 14
- file: pinpad_task15_seed001567.bag
  task: 15
- file: pinpad_task15_seed001589.bag
  task: 15
- file: pinpad_task16_seed001605.bag
  task: 16
- file: pinpad_task16_seed001635.bag
  task: 16
- file: pinpad_task17_seed001711.bag
  task: 17
- file: pinpad_task17_seed001757.bag
  task: 17
- file: pinpad_task19_seed001951.bag
  task: 19
- file: pinpad_task19_seed001957.bag
  task: 19
- file: pinpad_task20_seed002039.bag
  task: 20
- file: pinpad_task20_seed002055.bag
  task: 20
- file: pinpad_task21_seed002139.bag
  task: 21
- file: pinpad_task21_seed002190.bag
  task: 21
- file: pinpad_task22_seed002270.bag
  task: 22
- file: pinpad_task22_seed002271.bag
  task: 22
- file: pinpad_task23_seed002352.bag
  task: 23
- file: pinpad_task23_seed002381.bag
  task: 23
- file: pinpad_task25_seed002547.bag
  task: 25
- file: pinpad_task25_seed002599.bag
  task: 25
- file: pinpad_task26_seed002628.bag
  task: 26
- file: pinpad_task26_seed002658.bag
  task: 26
- file: pinpad_task27_seed002721.bag
  task: 27
- file: pinpad_task27_seed002774.bag
  task: 27
- file: pinpad_task28_seed002830.bag
  task: 28
- file: pinpad_task28_seed002873.bag
  task: 28
- file: pinpad_task29_seed002965.bag
  task: 29
- file: pinpad_task29_seed002977.bag
  task: 29

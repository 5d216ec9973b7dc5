# The paper's editorial slips: the ones no item of the notes can carry, because they change no mathematics.
#
#   at       where in the paper
#   line     the line (or lines) of the paper's plain text where the words stand, as one number or a list
#   printed  the words as printed, quoted in Russian, exactly; "…" leaves out a formula or the words between
#            two lines, and each piece between two "…" stands on one of the lines given
#   correct  the right form (in Russian where it is a spelling), and what it means
#   note     optional: why it matters, or what the notes do
#
# Found by reading the Russian text line by line, word by word. Rendered by the errata block of docs/errata.md
# (the section line `editorial | ... | derivations/editorial.yaml`); tests/test_errata.py checks that every
# row has its four fields and quotes Russian, and that the table is not empty. With LITPROOF_PAPER set to the
# paper's plain text, it also checks that every quoted piece stands on the line given.

# -- unfinished text ------------------------------------------------------------------------------

- at: "Abstract"
  line: 8
  printed: "В данной работе."
  correct: "An unfinished sentence ('In this work.'): the abstract has no content."
- at: "Conclusion, heading"
  line: 212
  printed: "Заклучение"
  correct: "Заключение ('Conclusion'): a letter missing."
  note: "The references page quotes the heading as printed, with its right form."
- at: "Conclusion"
  line: 214
  printed: "Данная работа является"
  correct: "An unfinished sentence ('This work is'): the conclusion has no content."

# -- misspellings ---------------------------------------------------------------------------------

- at: "§1, heading"
  line: 10
  printed: "Уравнения для камеры обскуры"
  correct: "камеры-обскуры: the compound is written with a hyphen."
- at: "§3, before the last chain"
  line: 126
  printed: "а так же замечая сходство с детерминантом"
  correct: "а также ('and also'): one word."
- at: "§3, after the last chain"
  line: 130
  printed: "единичный антисимметричный тензор 3-ранга"
  correct: "3-го ранга ('of rank 3'): the ending of the ordinal is missing, as the appendix writes it («тензора 3-го ранга»)."
- at: "App. A, the ranks 1 to 3"
  line: [226, 228, 230]
  printed: "Тензор 1 ранга: … Тензор 2 ранга: … Тензор 3 ранга:"
  correct: "Тензор 1-го (2-го, 3-го) ранга, or тензор ранга 1: the ordinal has no ending."
- at: "§4, before (21)"
  line: 166
  printed: "основное уравнение эпполярной геометрии"
  correct: "эпиполярной ('epipolar'): a letter missing; §5 spells it right."
- at: "§5, after (24)"
  line: 200
  printed: "это ни как не влияет на уравнения (24)"
  correct: "никак ('in no way'): one word."
- at: "App. A §1, before the second (a.2)"
  line: 264
  printed: "из векторов столбцов и векторов строк"
  correct: "векторов-столбцов и векторов-строк: with hyphens, as the paper writes them in the two sentences before."
- at: "App. A §5, before (a.12)"
  line: 322
  printed: "распишем ее по-компонентно"
  correct: "покомпонентно ('component by component'): one word, as the paper writes it in §3 and §4 and in the appendix's opening («покомпонентной записью»)."
- at: "References, item 3"
  line: 348
  printed: "G. Csürka"
  correct: "G. Csurka (Gabriella Csurka): the name has no umlaut."
  note: "The references page keeps the name as printed and gives the usual one beside it."
- at: "References, item 5"
  line: 351
  printed: "Ландау Л.Д. Лифшиц Е.М."
  correct: "Ландау Л.Д., Лифшиц Е.М.: a comma between the two authors."
- at: "References, item 5"
  line: 351
  printed: "учеб. Пособие"
  correct: "учеб. пособие: no capital inside the description."
- at: "References, item 5"
  line: 351
  printed: "-7-у изд.испр."
  correct: "7-е изд., испр. ('7th edition, revised'): the ordinal's ending is misprinted."
- at: "References, item 7"
  line: 353
  printed: "Conrad I. Poelman"
  correct: "Conrad J. Poelman: the author's middle initial is J."
  note: "The references page keeps the name as printed and gives the usual one beside it."
- at: "References, item 10"
  line: 356
  printed: "Universidade Technica de Lisboa Instituto Superior Rechnico"
  correct: "Universidade Técnica de Lisboa, Instituto Superior Técnico: 'Rechnico' is a misprint, and the accents are missing."
  note: "The references page keeps the title as printed and gives the normal spelling beside it."
- at: "References, item 10"
  line: 356
  printed: "Joao Paulo … Tese para obtencao do grau de doutor em Engenharia Electrotecnica"
  correct: "João, obtenção, Electrotécnica: the Portuguese letters lost their tilde and accent."

# -- missing words, wrong words and agreement -------------------------------------------------------

- at: "§1, under (2)"
  line: 30
  printed: "различен по оси x и y"
  correct: "по осям x и y ('along the x and y axes'): two axes, so the plural."
- at: "§1, under (8)"
  line: 76
  printed: "чтобы подчеркнуть, какая именно константа, и не терять"
  correct: "чтобы подчеркнуть, какая именно константа где стоит, ...: the clause has no verb ('to show which constant stands where')."
- at: "§1, last paragraph"
  line: 78
  printed: "Уравнения (7) получены в ряде предположений"
  correct: "при ряде предположений ('under a number of assumptions'): the wrong preposition."
- at: "§2, between (13) and (14)"
  line: [98, 102]
  printed: "Введя обозначения … Уравнения (12) принимают вид:"
  correct: "В обозначениях (13) уравнения (12) принимают вид, or Введя обозначения (13), запишем уравнения (12) в виде: the participle «введя» has no one to do it, since the sentence's subject is the equations; and one sentence runs across the display, so no capital."
- at: "§4, under (17)"
  line: 150
  printed: "Возвращаясь в (15) к обозначениям (14) и подставляя в (13) получим:"
  correct: "подставляя (13), получим: the names of (13) are put into the condition, not the condition into (13), as line 158 says («Подставляя в него обозначения из (13)»); a comma closes the participial phrase."
  note: "The sentence after (17) begins with the same return, «Возвращаясь от обозначений (15) к обозначениям (14)» (line 154): it is said twice."
- at: "§5, after (24)"
  line: 200
  printed: "где фундаментальная задается выражениями (23)"
  correct: "где фундаментальная матрица задается ('where the fundamental matrix is given'): the noun is missing."
- at: "App. A, opening"
  line: 218
  printed: "В иностранной литературе называется «Levi-Civita symbol» см."
  correct: "В иностранной литературе он называется «Levi-Civita symbol» (см. …): the verb has no subject (the heading stands in for it), and the reference wants its parentheses."
- at: "App. A §1, before (a.1)"
  line: 242
  printed: "Приведем фрагмент из 3."
  correct: "Приведем фрагмент из [6]: the only citation printed without brackets."
  note: "Which book the fragment is from is a departure of its own (dep-a1-source, in the Appendix A section above): as printed, 3 would be the report on the fundamental matrix."
- at: "App. A §4, before (a.3)"
  line: 280
  printed: "Для этого потребуются умение сворачивать"
  correct: "потребуется умение ('a skill will be needed'): the verb is plural, its subject singular."
- at: "App. A §4, before (a.4)"
  line: 284
  printed: "удовлетворяет всем свойствам ЕАС"
  correct: "The abbreviation ЕАС is used here and before (a.12) but never introduced; it stands for the unit antisymmetric symbol, which the appendix otherwise calls a tensor."
- at: "App. A §4, under (a.4)"
  line: 290
  printed: "Появление пары одинаковых линий ведет к обнулению конструкции"
  correct: "пары одинаковых индексов ('a pair of equal indices'): «линий» (rows or columns) makes the sentence argue from what it then gives as the reason («так как в детерминанте появляются одинаковые строки или столбцы»); a repeated index is what makes two rows or two columns of the determinant equal."
  note: "The appendix page reads it as a repeated index and links here."
- at: "App. A §4, under (a.4)"
  line: 290
  printed: "выполним свертку по например первой паре индексов"
  correct: "выполним свертку, например, по первой паре индексов ('contract, for example, over the first pair'): word order."
- at: "App. A §5, before (a.14)"
  line: 334
  printed: "В области применения – восстановление трехмерных сцен, Эпиполярная геометрия и фундаментальная матрица вводят следующие обозначения"
  correct: "The capital in «Эпиполярная» starts no sentence (it is §5's title, read as a second field), and the aside after the dash is never closed: «В области применения – восстановления трехмерных сцен, эпиполярной геометрии и фундаментальной матрицы – вводят следующие обозначения» ('in the fields where it is applied, the reconstruction of 3D scenes, epipolar geometry and the fundamental matrix, the following notation is used'). «вводят» without a subject is an ordinary indefinite-personal verb ('one introduces'), not a slip."
- at: "App. A §5, before (a.15)"
  line: 338
  printed: "откуда с учетом (a.13) в тензорной записи можно записать"
  correct: "с учетом (a.12) и (a.13): the first line of (a.15), (e_ijk a_j), is the matrix under (a.12); only the other two lines, −(e_ijk a_i) and −(e_ijk a_k), come from (a.13)."
- at: "App. A §5, after (a.15)"
  line: 342
  printed: "ранг равный двум (не превышающий, очевидно, что"
  correct: "ранг, равный двум (не превышающий двух; очевидно, что …): the number is missing, and the parenthesis runs on into the next clause."
- at: "App. A §5, after (a.15)"
  line: 342
  printed: "имеет нулевой детерминант, и ранг равный двум"
  correct: "имеет нулевой детерминант и ранг, равный двум: a single «и» joining the two objects of «имеет» takes no comma before it (the comma belongs after «ранг», before the participle)."
- at: "App. A §5, after (a.15)"
  line: 342
  printed: "образованная из компонент вектора … антисимметричная, при транспонировании меняет знак"
  correct: "Матрица …, образованная из компонент вектора …, антисимметричная, при транспонировании меняет знак: a comma closes the participial phrase. The full form «антисимметричная» as a predicate is correct Russian (the short «антисимметрична» would only be more bookish)."

- at: "§5, last paragraph"
  line: 204
  printed: "имеет координаты на первом изображении … , тогда,"
  correct: "The first image is written as a row, (x₀, y₀, 1), where (4) makes every image vector a column, (u, v, 1)ᵀ; the next line's product F ū₁ₚ needs the column."
  note: "Its index 0 is the p of the next line: a departure of its own (dep-epipolar-line-index, in the epipolar section above)."

# -- punctuation ------------------------------------------------------------------------------------

- at: "App. A §4, before (a.10)"
  line: 310
  printed: "Пример (двойное векторное произведение:"
  correct: "Пример (двойное векторное произведение): the parenthesis is never closed."
- at: "§1 under (1), under (2), under (8); §4 under (21)"
  line: [24, 30, 76, 170]
  printed: "Здесь … Где также предполагается … Что надо понимать … Где"
  correct: "здесь, где, что, где: each continues the sentence of the display before it (the line under (1) ends in a comma), so no capital."
- at: "§1 last paragraph; §2 before (9); §5 after (24)"
  line: [78, 82, 202]
  printed: "предполагалось что сетка … Следуя [3,4] запишем уравнения (7) используя обозначения (6) … естественно считается что изображения"
  correct: "предполагалось, что …; Следуя [3,4], запишем уравнения (7), используя обозначения (6); естественно, считается, что: commas missing around the participial phrases and before что."
- at: "§4 under (17), before (19); §5 before (24)"
  line: [154, 158, 206]
  printed: "Возвращаясь от обозначений (15) к обозначениям (14) получаем … Подставляя в него обозначения из (13) можно записать … обозначая … получим"
  correct: "Each participial phrase is closed by a comma: «… к обозначениям (14), получаем», «… из (13), можно записать», «обозначая …, получим»."
- at: "§5, after (24)"
  line: 200
  printed: "с точностью до множителя, действительно, это ни как не влияет"
  correct: "с точностью до множителя: действительно, это никак не влияет: two sentences joined by a comma."
- at: "§5, after (24)"
  line: 200
  printed: "Таким образом фундаментальная матрица из 9 элементов"
  correct: "«Таким образом, фундаментальная матрица …»: the introductory «таким образом» ('so', 'thus') is set off by a comma."
- at: "App. A, the cyclic rule"
  line: 234
  printed: "В частном случае тензора 3-го ранга, можно сформулировать правило … Для ранга выше 3, это правило НЕ применимо."
  correct: "No comma between the circumstance and the verb: «В частном случае тензора 3-го ранга можно сформулировать правило», «Для ранга выше 3 это правило неприменимо»."
- at: "App. A §1, before (a.1), and in the quoted passage"
  line: [242, 244, 246]
  printed: "полученных вычеркиванием строк и столбцов [6] либо через элементы матрицы … Например из чисел … Например при … Итак общее число"
  correct: "«[6], либо через элементы»: a comma before the second «либо»; «Например,», «Итак,»: the opening words are set off."
- at: "App. A §1, before (a.2); §4, before (a.3) and under (a.4)"
  line: [256, 280, 290]
  printed: "Поэтому, формулу … Однако это не так и все удобство … как в первом, так и во втором тензоре приводит"
  correct: "«Поэтому формулу»: no comma; «это не так, и всё удобство»: a comma joins two clauses; «как в первом, так и во втором тензоре, приводит»: the pair is set off on both sides."
- at: "App. A §4, after (a.10)"
  line: 314
  printed: "с использованием скалярных и векторных произведений"
  correct: "The paragraph has no full stop."
- at: "App. A §5, before (a.12)"
  line: 322
  printed: "Пользуясь определением ЕАС распишем"
  correct: "Пользуясь определением ЕАС, распишем: a comma closes the participial phrase."
